#include "robot/arm_model.hpp"

#include <cmath>

namespace handover {
namespace {

Eigen::Matrix3d rotation_about_x(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

// The inertia of a point mass at r about the origin: m (|r|² 1 − r rᵀ).
Eigen::Matrix3d point_inertia(double mass_kg, const Eigen::Vector3d& r) {
  return mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

}  // namespace

// The payload rides on link 4 through the fixed tool transform, so it is merged into link 4's
// body once here (parallel-axis theorem) instead of being carried as a fifth body.
ArmModel::ArmModel(Wam4Parameters parameters) : parameters_(std::move(parameters)) {
  for (int i = 0; i < kArmJointCount; ++i) {
    const MassProperties& link = parameters_.joints[i].link;
    bodies_[i] = {link.mass_kg, link.center_of_mass_m, link.inertia_about_center_of_mass_kg_m2};
    twist_[i] = rotation_about_x(parameters_.joints[i].dh.alpha_rad);
  }
  tool_twist_ = rotation_about_x(parameters_.tool.alpha_rad);
  const MassProperties& payload = parameters_.payload;
  if (payload.mass_kg == 0.0) return;
  Body& last = bodies_[kArmJointCount - 1];
  const Eigen::Vector3d payload_center =
      Eigen::Vector3d(parameters_.tool.a_m, 0.0, parameters_.tool.d_m) +
      tool_twist_ * payload.center_of_mass_m;
  const double mass_kg = last.mass_kg + payload.mass_kg;
  const Eigen::Vector3d center =
      (last.mass_kg * last.center_of_mass_m + payload.mass_kg * payload_center) / mass_kg;
  last.inertia_kg_m2 =
      last.inertia_kg_m2 + point_inertia(last.mass_kg, last.center_of_mass_m - center) +
      tool_twist_ * payload.inertia_about_center_of_mass_kg_m2 * tool_twist_.transpose() +
      point_inertia(payload.mass_kg, payload_center - center);
  last.mass_kg = mass_kg;
  last.center_of_mass_m = center;
}

// T_i = T_{i−1} · Rz(q_i) · Tz(d_i) · Tx(a_i) · Rx(α_i), from the base pose; the tool plate is
// one more DH transform at θ = 0.
ArmModel::Frames ArmModel::frames(const JointVector& joint_angles_rad) const {
  Frames f;
  Eigen::Matrix3d rotation = parameters_.base_in_world.linear();
  Eigen::Vector3d origin = parameters_.base_in_world.translation();
  for (int i = 0; i < kArmJointCount; ++i) {
    const DhRow& dh = parameters_.joints[i].dh;
    const double c = std::cos(joint_angles_rad(i)), s = std::sin(joint_angles_rad(i));
    f.axis[i] = rotation.col(2);
    f.axis_point[i] = origin;
    origin += rotation * Eigen::Vector3d(dh.a_m * c, dh.a_m * s, dh.d_m);
    Eigen::Matrix3d turned;  // rotation · Rz(q_i)
    turned.col(0) = c * rotation.col(0) + s * rotation.col(1);
    turned.col(1) = c * rotation.col(1) - s * rotation.col(0);
    turned.col(2) = rotation.col(2);
    rotation = turned * twist_[i];
    f.origin[i] = origin;
    f.center_of_mass[i] = origin + rotation * bodies_[i].center_of_mass_m;
    f.inertia[i] = rotation * bodies_[i].inertia_kg_m2 * rotation.transpose();
  }
  f.tool_position =
      origin + rotation * Eigen::Vector3d(parameters_.tool.a_m, 0.0, parameters_.tool.d_m);
  f.tool_rotation = rotation * tool_twist_;
  return f;
}

PositionJacobian ArmModel::tool_jacobian(const Frames& f) const {
  PositionJacobian jacobian;
  for (int j = 0; j < kArmJointCount; ++j)
    jacobian.col(j) = f.axis[j].cross(f.tool_position - f.axis_point[j]);
  return jacobian;
}

// Outward: each link's angular velocity and acceleration and the acceleration of its frame
// origin and centre of mass, all in the world frame (with q̈ = 0, ω̇ only gains ω × ż q̇ and
// gravity enters as an upward acceleration of the base). Inward: τ_j = z_j · Σ_{b ≥ j} (n_b +
// (c_b − o_{j−1}) × f_b), with f_b = m_b a_b and n_b = I_b ω̇_b + ω_b × I_b ω_b.
JointTorques ArmModel::newton_euler(const Frames& f, const JointVector& joint_rates_rad_per_s,
                                    double gravity_m_per_s2) const {
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(), omega_rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d origin_acceleration(0.0, 0.0, gravity_m_per_s2);
  std::array<Eigen::Vector3d, kArmJointCount> force, moment;
  for (int i = 0; i < kArmJointCount; ++i) {
    const Eigen::Vector3d spin = f.axis[i] * joint_rates_rad_per_s(i);
    omega_rate += omega.cross(spin);
    omega += spin;
    const Eigen::Vector3d to_origin = f.origin[i] - f.axis_point[i];
    origin_acceleration += omega_rate.cross(to_origin) + omega.cross(omega.cross(to_origin));
    const Eigen::Vector3d to_center = f.center_of_mass[i] - f.origin[i];
    const Eigen::Vector3d center_acceleration =
        origin_acceleration + omega_rate.cross(to_center) + omega.cross(omega.cross(to_center));
    force[i] = bodies_[i].mass_kg * center_acceleration;
    moment[i] = f.inertia[i] * omega_rate + omega.cross(f.inertia[i] * omega);
  }
  JointTorques torques;
  for (int j = 0; j < kArmJointCount; ++j) {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int b = j; b < kArmJointCount; ++b)
      total += moment[b] + (f.center_of_mass[b] - f.axis_point[j]).cross(force[b]);
    torques(j) = f.axis[j].dot(total);
  }
  return torques;
}

// M = Σ_b m_b J_v,bᵀ J_v,b + J_ω,bᵀ I_b J_ω,b, column j of body b's Jacobians being
// z_j × (c_b − o_{j−1}) and z_j for the joints j ≤ b that move it.
MassMatrix ArmModel::mass_matrix(const Frames& f) const {
  MassMatrix mass = MassMatrix::Zero();
  for (int b = 0; b < kArmJointCount; ++b) {
    PositionJacobian linear = PositionJacobian::Zero(), angular = PositionJacobian::Zero();
    for (int j = 0; j <= b; ++j) {
      linear.col(j) = f.axis[j].cross(f.center_of_mass[b] - f.axis_point[j]);
      angular.col(j) = f.axis[j];
    }
    mass.noalias() += bodies_[b].mass_kg * linear.transpose() * linear;
    mass.noalias() += angular.transpose() * (f.inertia[b] * angular);
  }
  return mass;
}

Eigen::Vector3d ArmModel::tool_position_m(const JointVector& joint_angles_rad) const {
  return frames(joint_angles_rad).tool_position;
}

Eigen::Quaterniond ArmModel::tool_orientation(const JointVector& joint_angles_rad) const {
  return Eigen::Quaterniond(frames(joint_angles_rad).tool_rotation);
}

PositionJacobian ArmModel::position_jacobian(const JointVector& joint_angles_rad) const {
  return tool_jacobian(frames(joint_angles_rad));
}

MassMatrix ArmModel::mass_matrix(const JointVector& joint_angles_rad) const {
  return mass_matrix(frames(joint_angles_rad));
}

JointTorques ArmModel::coriolis_torques(const JointVector& joint_angles_rad,
                                        const JointVector& joint_rates_rad_per_s) const {
  return newton_euler(frames(joint_angles_rad), joint_rates_rad_per_s, 0.0);
}

JointTorques ArmModel::gravity_torques(const JointVector& joint_angles_rad) const {
  return newton_euler(frames(joint_angles_rad), JointVector::Zero(), parameters_.gravity_m_per_s2);
}

JointTorques ArmModel::bias_torques(const JointVector& joint_angles_rad,
                                    const JointVector& joint_rates_rad_per_s) const {
  return newton_euler(frames(joint_angles_rad), joint_rates_rad_per_s,
                      parameters_.gravity_m_per_s2);
}

ArmStatics ArmModel::statics(const JointVector& joint_angles_rad) const {
  const Frames f = frames(joint_angles_rad);
  return {f.tool_position, tool_jacobian(f),
          newton_euler(f, JointVector::Zero(), parameters_.gravity_m_per_s2)};
}

ArmDynamicsTerms ArmModel::dynamics(const JointVector& joint_angles_rad,
                                    const JointVector& joint_rates_rad_per_s) const {
  const Frames f = frames(joint_angles_rad);
  return {f.tool_position, tool_jacobian(f), mass_matrix(f),
          newton_euler(f, joint_rates_rad_per_s, parameters_.gravity_m_per_s2)};
}

}  // namespace handover
