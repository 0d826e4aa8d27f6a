#pragma once
// Whether a Bullet trial handed the object over, read from its trace alone (the contact-derived
// mode and the trial's drawn physics in the extra columns), and if not, which failure it was
// and why, in words for the trial record.
#include "core/trace.hpp"
#include "plants/plant.hpp"

namespace handover {

// `trace` is a Bullet plant trace (its extra columns) whose commands include WAM2-CLOSE and
// WAM2-OPEN: the verdict is taken just before WAM2-OPEN's window opens, as the trace records it
// (an executive may have moved it from the task file's time, or added it to abort), or at the
// run's last sample when there is none (an executive that backed away). Failures: "missed" (WAM2
// closed beside the object), "dropped" (it left WAM1's hand before WAM2 closed), "stuck" (WAM1
// still holds it: with WAM2's, or alone after the pull-away drew it out of WAM2's hand),
// "slipped" (it left WAM2's hand with WAM1's open). A hand carries the object when its pads
// press with more than `normal_force_threshold_N`.
TransferOutcome transfer_outcome(const Trace& trace, double gravity_m_per_s2,
                                 double normal_force_threshold_N);

}  // namespace handover
