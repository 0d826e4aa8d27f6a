#include "robot/impedance_controller.hpp"

namespace handover {
namespace {

constexpr int kTwistJoint = 2;  // q3, the paper's orientation joint

}  // namespace

Eigen::Vector4d ImpedanceGains::stiffness() const {
  return {stiffness_N_per_m.x(), stiffness_N_per_m.y(), stiffness_N_per_m.z(),
          q3_stiffness_N_m_per_rad};
}

Eigen::Vector4d ImpedanceGains::damping() const {
  return {damping_N_s_per_m.x(), damping_N_s_per_m.y(), damping_N_s_per_m.z(),
          q3_damping_N_m_s_per_rad};
}

const ConfigSchema<ImpedanceControllerConfig>& impedance_controller_config_schema() {
  constexpr Range kGain{0.0, 1e5};
  using G = ImpedanceGains;
  static const ConfigSchema<G> gains{
      field("stiffness_N_per_m", &G::stiffness_N_per_m, kGain),
      field("damping_N_s_per_m", &G::damping_N_s_per_m, kGain),
      field("q3_stiffness_N_m_per_rad", &G::q3_stiffness_N_m_per_rad, kGain),
      field("q3_damping_N_m_s_per_rad", &G::q3_damping_N_m_s_per_rad, kGain),
  };
  using C = ImpedanceControllerConfig;
  static const ConfigSchema<C> schema{
      flattened(&C::gains, gains),
      field("model_mass_scale", &C::model_mass_scale, Range{0.5, 1.5}),
  };
  return schema;
}

ImpedanceControllerConfig load_impedance_controller_config(const std::string& path) {
  return impedance_controller_config_schema().read(ConfigMap::load_file(path));
}

Eigen::Matrix4d compound_jacobian(const PositionJacobian& position_jacobian) {
  Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
  jacobian.topRows<3>() = position_jacobian;
  jacobian(3, kTwistJoint) = 1.0;
  return jacobian;
}

JointTorques impedance_torques(const ArmModel& controller_model,
                               const JointVector& joint_angles_rad,
                               const JointVector& joint_rates_rad_per_s,
                               const CompoundSetPoint& set_point, const ImpedanceGains& gains) {
  const ArmStatics arm = controller_model.statics(joint_angles_rad);
  const Eigen::Matrix4d jacobian = compound_jacobian(arm.position_jacobian);
  Eigen::Vector4d error;  // a − a_d
  error.head<3>() = arm.tool_position_m - set_point.position_m;
  error(3) = joint_angles_rad(kTwistJoint) - set_point.q3_rad;
  Eigen::Vector4d rate_error = jacobian * joint_rates_rad_per_s;  // ȧ − ȧ_d
  rate_error.head<3>() -= set_point.velocity_m_per_s;
  rate_error(3) -= set_point.q3_rate_rad_per_s;

  const Eigen::Vector4d force =
      gains.stiffness().cwiseProduct(error) + gains.damping().cwiseProduct(rate_error);
  const JointTorques torques = arm.gravity_torques_N_m - jacobian.transpose() * force;
  const JointTorques limits = controller_model.parameters().torque_limits_N_m();
  return torques.cwiseMax(-limits).cwiseMin(limits);
}

CompoundSetPoint compound_set_point(const Trajectory& set_points, double time_s) {
  const SetPoint s = set_points.sample(time_s);
  return {s.position_m, s.q3_rad, s.velocity_m_per_s, s.q3_rate_rad_per_s};
}

ArmController::ArmController(const Wam4Parameters& arm, const ImpedanceControllerConfig& config)
    : model_(with_scaled_masses(arm, config.model_mass_scale)), gains_(config.gains) {}

JointTorques ArmController::tick(const Trajectory& set_points, const JointVector& joint_angles_rad,
                                 const JointVector& joint_rates_rad_per_s, double time_s) const {
  return impedance_torques(model_, joint_angles_rad, joint_rates_rad_per_s,
                           compound_set_point(set_points, time_s), gains_);
}

}  // namespace handover
