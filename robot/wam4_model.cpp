#include "robot/wam4_model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace handover {
namespace {

constexpr Range kAngleRad{-2.0 * std::numbers::pi, 2.0 * std::numbers::pi};
constexpr Range kLengthM{-2.0, 2.0};  // a WAM link is well under a metre

DhRow read_dh_row(const ConfigMap& config) {
  DhRow row;
  row.alpha_rad = config.number("alpha_rad", kAngleRad);
  row.a_m = config.number("a_m", kLengthM);
  row.d_m = config.number("d_m", kLengthM);
  config.reject_unknown_keys();
  return row;
}

// A physical inertia tensor is symmetric with principal moments that are non-negative (positive
// for a real link) and obey the triangle inequality; anything else breaks the dynamics silently.
Eigen::Matrix3d read_inertia(const ConfigMap& config, const std::string& key, bool allow_zero) {
  const Eigen::Matrix3d inertia = config.matrix(key, 3, 3);
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9)
    throw config.error(key, "inertia tensor must be symmetric");
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double smallest_allowed = allow_zero ? 0.0 : 1e-12;
  if (moments.minCoeff() < smallest_allowed)
    throw config.error(key, allow_zero ? "inertia tensor must be positive semi-definite"
                                       : "inertia tensor must be positive definite");
  const double tolerance = 1e-9 * moments.sum();
  for (int i = 0; i < 3; ++i)
    if (moments(i) > moments((i + 1) % 3) + moments((i + 2) % 3) + tolerance)
      throw config.error(key, "principal moments of inertia violate the triangle inequality");
  return inertia;
}

MassProperties read_mass_properties(const ConfigMap& config, bool allow_zero) {
  MassProperties body;
  body.mass_kg = config.number("mass_kg", allow_zero ? kNonNegative : Range{1e-3, 100.0});
  body.center_of_mass_m = config.vector3("center_of_mass_m", kLengthM);
  body.inertia_about_center_of_mass_kg_m2 =
      read_inertia(config, "inertia_about_center_of_mass_kg_m2", allow_zero);
  config.reject_unknown_keys();
  return body;
}

ArmJoint read_joint(const ConfigMap& config) {
  ArmJoint joint;
  joint.dh = read_dh_row(config.map("dh"));
  joint.link = read_mass_properties(config.map("link"), false);
  const std::vector<double> limits = config.numbers("limits_rad", 2, kAngleRad);
  if (limits[0] >= limits[1])
    throw config.error("limits_rad", "expected [lower, upper] with lower < upper");
  joint.lower_limit_rad = limits[0];
  joint.upper_limit_rad = limits[1];
  joint.torque_limit_N_m = config.number("torque_limit_N_m", Range{1e-3, 1000.0});
  joint.viscous_friction_N_m_s_per_rad =
      config.number("viscous_friction_N_m_s_per_rad", Range{0.0, 100.0});
  joint.coulomb_friction_N_m = config.number("coulomb_friction_N_m", Range{0.0, 100.0});
  joint.encoder_counts_per_rad = config.number("encoder_counts_per_rad", Range{1.0, 1e9});
  config.reject_unknown_keys();
  return joint;
}

}  // namespace

Eigen::Isometry3d read_base_pose(const ConfigMap& config) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = config.vector3("position_m", Range{-100.0, 100.0});
  const double yaw_rad = config.number("yaw_deg", Range{-360.0, 360.0}) * std::numbers::pi / 180.0;
  base.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  config.reject_unknown_keys();
  return base;
}

JointVector Wam4Parameters::lower_limits_rad() const {
  JointVector limits;
  for (int i = 0; i < kArmJointCount; ++i) limits(i) = joints[i].lower_limit_rad;
  return limits;
}

JointVector Wam4Parameters::upper_limits_rad() const {
  JointVector limits;
  for (int i = 0; i < kArmJointCount; ++i) limits(i) = joints[i].upper_limit_rad;
  return limits;
}

JointVector Wam4Parameters::torque_limits_N_m() const {
  JointVector limits;
  for (int i = 0; i < kArmJointCount; ++i) limits(i) = joints[i].torque_limit_N_m;
  return limits;
}

Wam4Parameters read_wam4_parameters(const ConfigMap& config) {
  Wam4Parameters parameters;
  parameters.name = config.text("name");
  parameters.base_in_world = read_base_pose(config.map("base"));
  parameters.gravity_m_per_s2 = config.number("gravity_m_per_s2", Range{0.0, 100.0});
  const std::vector<ConfigMap> joints = config.map_list("joints");
  if (joints.size() != kArmJointCount)
    throw config.error("joints", "expected " + std::to_string(kArmJointCount) + " joints");
  for (int i = 0; i < kArmJointCount; ++i) parameters.joints[i] = read_joint(joints[i]);
  parameters.tool = read_dh_row(config.map("tool"));
  parameters.payload = read_mass_properties(config.map("payload"), true);
  config.reject_unknown_keys();
  return parameters;
}

Wam4Parameters load_wam4_parameters(const std::string& path) {
  return read_wam4_parameters(ConfigMap::load_file(path));
}

Wam4Parameters with_scaled_masses(const Wam4Parameters& parameters, double scale) {
  Wam4Parameters scaled = parameters;
  auto scale_body = [scale](MassProperties& body) {
    body.mass_kg *= scale;
    body.inertia_about_center_of_mass_kg_m2 *= scale;
  };
  for (ArmJoint& joint : scaled.joints) scale_body(joint.link);
  scale_body(scaled.payload);
  return scaled;
}

}  // namespace handover
