#pragma once
// The message of the InputError an action throws, or "no error": tests compare it whole.
#include <string>

#include "core/error.hpp"

namespace handover::testing {

template <typename Action>
std::string input_error_message(Action action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace handover::testing
