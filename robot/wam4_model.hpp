#pragma once
// The parameters of one 4-DOF Barrett WAM (docs/wam4.md): its base pose in the world, the standard
// Denavit-Hartenberg table, mass properties, the payload at the tool, and joint-level limits,
// friction and encoder resolution. Plain data, constant after loading, safe to share.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/config_schema.hpp"

namespace handover {

inline constexpr int kArmJointCount = 4;
using JointVector = Eigen::Matrix<double, kArmJointCount, 1>;
using JointTorques = JointVector;  // N·m, one per joint

// One row of the standard DH table: T = Rz(θ) · Tz(d) · Tx(a) · Rx(α), θ the joint angle.
struct DhRow {
  double alpha_rad = 0.0;
  double a_m = 0.0;
  double d_m = 0.0;
};

// A rigid body's mass properties in the frame it rides in.
struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_center_of_mass_kg_m2 = Eigen::Matrix3d::Zero();
};

struct ArmJoint {
  DhRow dh;
  MassProperties link;  // the link this joint moves, in that link's DH frame
  double lower_limit_rad = 0.0;
  double upper_limit_rad = 0.0;
  double torque_limit_N_m = 0.0;
  double viscous_friction_N_m_s_per_rad = 0.0;
  double coulomb_friction_N_m = 0.0;
  double encoder_counts_per_rad = 1.0;  // quantisation of the measured angle
};

struct Wam4Parameters {
  std::string name;
  Eigen::Isometry3d base_in_world = Eigen::Isometry3d::Identity();  // z up
  double gravity_m_per_s2 = 9.81;
  std::array<ArmJoint, kArmJointCount> joints;
  DhRow tool;              // fixed (θ = 0) transform from link 4 to the tool plate
  MassProperties payload;  // hand and whatever it carries, in the tool-plate frame

  JointVector lower_limits_rad() const;
  JointVector upper_limits_rad() const;
  JointVector torque_limits_N_m() const;
};

// An arm's base pose in the world: {position_m: [x, y, z], yaw_deg} (a turn about z up).
Eigen::Isometry3d read_base_pose(const ConfigMap& config);
// The `base` key's description, with its fields, for a schema that reads it.
FieldDescription base_pose_description(Presence presence);

// Every field of an arm file, validated; unknown keys are errors.
const ConfigSchema<Wam4Parameters>& wam4_parameters_schema();
Wam4Parameters load_wam4_parameters(const std::string& path);

// The same arm with every mass and inertia (links and payload) multiplied by `scale`: the
// model a controller holds when its gravity compensation is off by a few percent.
Wam4Parameters with_scaled_masses(const Wam4Parameters& parameters, double scale);

}  // namespace handover
