#pragma once
// The simulated WAM's libbarrett: connecting an Output to an Input.
#include "barrett/systems/abstract/system.h"

namespace barrett {
namespace systems {

// An Input has one Output; connecting it again replaces the first.
template <typename T>
void connect(System::Output<T>& output, System::Input<T>& input) {
  input.connectTo(output);
}

}  // namespace systems
}  // namespace barrett
