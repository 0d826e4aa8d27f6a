#include "robot/wam4_model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace handover {
namespace {

constexpr Range kAngleRad{-2.0 * std::numbers::pi, 2.0 * std::numbers::pi};
constexpr Range kLengthM{-2.0, 2.0};  // a WAM link is well under a metre

const ConfigSchema<DhRow>& dh_row_schema() {
  static const ConfigSchema<DhRow> schema{
      field("alpha_rad", &DhRow::alpha_rad, kAngleRad),
      field("a_m", &DhRow::a_m, kLengthM),
      field("d_m", &DhRow::d_m, kLengthM),
  };
  return schema;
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

// A link's mass properties (positive), or the payload's (which may be nothing at all).
const ConfigSchema<MassProperties>& mass_properties_schema(bool allow_zero) {
  using M = MassProperties;
  auto make = [](bool zero) {
    return ConfigSchema<M>{
        field("mass_kg", &M::mass_kg, zero ? kNonNegative : Range{1e-3, 100.0}),
        field("center_of_mass_m", &M::center_of_mass_m, kLengthM),
        custom<M>(describe_field("inertia_about_center_of_mass_kg_m2", "3×3 matrix",
                                 Presence::kRequired, zero ? "symmetric, PSD" : "symmetric, PD"),
                  [zero](const ConfigMap& map, M& body) {
                    body.inertia_about_center_of_mass_kg_m2 =
                        read_inertia(map, "inertia_about_center_of_mass_kg_m2", zero);
                  }),
    };
  };
  static const ConfigSchema<M> link = make(false), payload = make(true);
  return allow_zero ? payload : link;
}

const ConfigSchema<ArmJoint>& joint_schema() {
  using J = ArmJoint;
  static const ConfigSchema<J> schema{
      section("dh", &J::dh, dh_row_schema()),
      section("link", &J::link, mass_properties_schema(false)),
      custom<J>(describe_field("limits_rad", "[lower, upper]", Presence::kRequired,
                               describe_range(kAngleRad)),
                [](const ConfigMap& map, J& joint) {
                  const std::vector<double> limits = map.numbers("limits_rad", 2, kAngleRad);
                  if (limits[0] >= limits[1])
                    throw map.error("limits_rad", "expected [lower, upper] with lower < upper");
                  joint.lower_limit_rad = limits[0];
                  joint.upper_limit_rad = limits[1];
                }),
      field("torque_limit_N_m", &J::torque_limit_N_m, Range{1e-3, 1000.0}),
      field("viscous_friction_N_m_s_per_rad", &J::viscous_friction_N_m_s_per_rad,
            Range{0.0, 100.0}),
      field("coulomb_friction_N_m", &J::coulomb_friction_N_m, Range{0.0, 100.0}),
      field("encoder_counts_per_rad", &J::encoder_counts_per_rad, Range{1.0, 1e9}),
  };
  return schema;
}

// An arm's base pose as written: a position and a turn about z up.
struct BasePose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
};

const ConfigSchema<BasePose>& base_pose_schema() {
  static const ConfigSchema<BasePose> schema{
      field("position_m", &BasePose::position_m, Range{-100.0, 100.0}),
      field("yaw_deg", &BasePose::yaw_deg, Range{-360.0, 360.0}),
  };
  return schema;
}

FieldDescription joints_description() {
  FieldDescription d = describe_field("joints", "list of 4 mappings", Presence::kRequired);
  d.fields = joint_schema().fields();
  return d;
}

}  // namespace

FieldDescription base_pose_description(Presence presence) {
  FieldDescription d = describe_field("base", "mapping", presence);
  d.fields = base_pose_schema().fields();
  return d;
}

Eigen::Isometry3d read_base_pose(const ConfigMap& config) {
  const BasePose pose = base_pose_schema().read(config);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = pose.position_m;
  base.linear() =
      Eigen::AngleAxisd(pose.yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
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

const ConfigSchema<Wam4Parameters>& wam4_parameters_schema() {
  using W = Wam4Parameters;
  static const ConfigSchema<W> schema{
      field("name", &W::name),
      custom<W>(base_pose_description(Presence::kRequired),
                [](const ConfigMap& map, W& arm) {
                  arm.base_in_world = read_base_pose(map.map("base"));
                }),
      field("gravity_m_per_s2", &W::gravity_m_per_s2, Range{0.0, 100.0}),
      custom<W>(joints_description(),
                [](const ConfigMap& map, W& arm) {
                  const std::vector<ConfigMap> joints = map.map_list("joints");
                  if (joints.size() != kArmJointCount)
                    throw map.error("joints",
                                    "expected " + std::to_string(kArmJointCount) + " joints");
                  for (int i = 0; i < kArmJointCount; ++i)
                    arm.joints[i] = joint_schema().read(joints[i]);
                }),
      section("tool", &W::tool, dh_row_schema()),
      section("payload", &W::payload, mass_properties_schema(true)),
  };
  return schema;
}

Wam4Parameters load_wam4_parameters(const std::string& path) {
  return wam4_parameters_schema().read(ConfigMap::load_file(path));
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
