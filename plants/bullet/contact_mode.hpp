#pragma once
// WAM2's true grasp mode read from the contacts: which hands press on the object (both → both,
// WAM2 alone → WAM2, otherwise empty), a change counting only once it has held for the
// debounce time, so that a contact flickering for a step or two is not a mode change.
#include "core/modes.hpp"
#include "plants/bullet/bullet_plant_config.hpp"

namespace handover {

GraspMode carrying_mode(bool wam1_carries, bool wam2_carries);

class ContactModeReader {
 public:
  ContactModeReader(const ContactModeConfig& config, GraspMode initial);
  // The mode after seeing the hands' normal forces on the object at `time_s` (non-decreasing).
  GraspMode update(double time_s, double wam1_normal_force_N, double wam2_normal_force_N);
  GraspMode mode() const { return mode_; }

 private:
  ContactModeConfig config_;
  GraspMode mode_;
  GraspMode candidate_;
  double candidate_since_s_ = 0.0;
};

}  // namespace handover
