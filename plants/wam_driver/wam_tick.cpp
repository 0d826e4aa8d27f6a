#include "plants/wam_driver/wam_tick.hpp"

namespace handover {
namespace {

JointVector joint_vector(const BarrettArm::Joints& joints) {
  return Eigen::Map<const JointVector>(joints.data());
}

}  // namespace

void WamTick::tick(long index, const BarrettArm::Joints& angles, const BarrettArm::Joints& rates,
                   BarrettArm::Joints& torques) noexcept {
  const double t = static_cast<double>(index) * period_s_;
  const JointVector q = joint_vector(angles), q_rate = joint_vector(rates);
  const JointTorques tau = controller_.tick(plan_.current().wam2, q, q_rate, t);
  Eigen::Map<JointVector>(torques.data()) = tau;
  recorder_.push({t, q, q_rate, tau});
}

}  // namespace handover
