#include "plants/bullet/contact_mode.hpp"

namespace handover {

GraspMode carrying_mode(bool wam1_carries, bool wam2_carries) {
  if (!wam2_carries) return GraspMode::empty;
  return wam1_carries ? GraspMode::both : GraspMode::WAM2;
}

ContactModeReader::ContactModeReader(const ContactModeConfig& config, GraspMode initial)
    : config_(config), mode_(initial), candidate_(initial) {}

GraspMode ContactModeReader::update(double time_s, double wam1_normal_force_N,
                                    double wam2_normal_force_N) {
  const double threshold = config_.normal_force_threshold_N;
  const GraspMode seen =
      carrying_mode(wam1_normal_force_N > threshold, wam2_normal_force_N > threshold);
  if (seen != candidate_) {
    candidate_ = seen;
    candidate_since_s_ = time_s;
  }
  if (candidate_ != mode_ && time_s - candidate_since_s_ >= config_.debounce_s - 1e-12)
    mode_ = candidate_;
  return mode_;
}

}  // namespace handover
