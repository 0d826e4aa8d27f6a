#pragma once
// Which hands hold the object, from WAM2's grasp mode and the command that changed it.
// The mode fixes WAM2's hand (empty: open, WAM2: only WAM2, both: both); WAM1's hand is only
// fixed by modes WAM2 and both, so in mode empty it keeps what WAM1's own commands made it:
// closed from its WAM1-CLOSE, open from its WAM1-OPEN (in "stuck", WAM1-OPEN leaves mode both,
// so WAM1 keeps holding after WAM2 lets go).
#include "core/modes.hpp"

namespace handover {

struct GraspAttachments {
  bool wam1 = false;
  bool wam2 = false;
  bool any() const { return wam1 || wam2; }
  bool operator==(const GraspAttachments&) const = default;
};

GraspAttachments attachments_at_start(GraspMode initial_mode);
GraspAttachments attachments_after(HandCommand command, GraspMode new_mode,
                                   GraspAttachments before);

}  // namespace handover
