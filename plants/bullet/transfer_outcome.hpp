#pragma once
// Whether a Bullet trial handed the object over, read from its trace alone (the contact-derived
// mode and the trial's drawn physics in the extra columns), and if not, which failure it was
// and why, in words for the trial record.
#include <string>

#include "core/task.hpp"
#include "core/trace.hpp"

namespace handover {

struct TransferOutcome {
  bool transferred = false;  // WAM2 alone carried the object when its WAM2-OPEN window opened
  std::string failure;       // "missed", "stuck", "slipped"; empty when transferred
  std::string cause;         // the physical reason, with its numbers
};

// `trace` is a Bullet plant trace (its extra columns) of `task`, which has a WAM2-OPEN command.
TransferOutcome transfer_outcome(const Trace& trace, const Task& task, double gravity_m_per_s2);

}  // namespace handover
