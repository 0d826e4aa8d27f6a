#include "plants/arm/grasp_attachments.hpp"

namespace handover {

GraspAttachments attachments_at_start(GraspMode initial_mode) {
  return {initial_mode == GraspMode::both, initial_mode != GraspMode::empty};
}

GraspAttachments attachments_after(HandCommand command, GraspMode new_mode,
                                   GraspAttachments before) {
  GraspAttachments after;
  after.wam2 = new_mode != GraspMode::empty;
  if (new_mode == GraspMode::both)
    after.wam1 = true;
  else if (new_mode == GraspMode::WAM2)
    after.wam1 = false;
  else if (command == HandCommand::WAM1_CLOSE)
    after.wam1 = true;
  else if (command == HandCommand::WAM1_OPEN)
    after.wam1 = false;
  else
    after.wam1 = before.wam1;
  return after;
}

}  // namespace handover
