#pragma once
// Kinematics and rigid-body dynamics of one WAM4 in the world frame: tool pose, position
// Jacobian, and the terms of M(q) q̈ + C(q, q̇) q̇ + g(q) = τ. Written out for the four-joint
// chain (one pass over the links, recursive Newton-Euler for the bias torques, the mass matrix
// from the bodies' Jacobians) rather than through orocos-kdl's solvers, which were two thirds of
// the two-arm plant's time; tests/support/kdl_arm.hpp keeps KDL as the independent reference.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "robot/wam4_model.hpp"

namespace handover {

using PositionJacobian = Eigen::Matrix<double, 3, kArmJointCount>;
using MassMatrix = Eigen::Matrix<double, kArmJointCount, kArmJointCount>;

// Everything a simulator needs of one arm at one state, from one pass.
struct ArmDynamicsTerms {
  Eigen::Vector3d tool_position_m = Eigen::Vector3d::Zero();
  PositionJacobian position_jacobian = PositionJacobian::Zero();
  MassMatrix mass_matrix = MassMatrix::Zero();
  JointTorques bias_torques_N_m = JointTorques::Zero();  // C(q, q̇) q̇ + g(q)
};

// What a controller needs of one arm at one pose, from one pass.
struct ArmStatics {
  Eigen::Vector3d tool_position_m = Eigen::Vector3d::Zero();
  PositionJacobian position_jacobian = PositionJacobian::Zero();
  JointTorques gravity_torques_N_m = JointTorques::Zero();
};

// Plain data: copies are independent and calls are const and thread-safe.
class ArmModel {
 public:
  explicit ArmModel(Wam4Parameters parameters);

  const Wam4Parameters& parameters() const { return parameters_; }

  // Origin of the tool plate in the world frame.
  Eigen::Vector3d tool_position_m(const JointVector& joint_angles_rad) const;
  // Orientation of the tool plate in the world frame.
  Eigen::Quaterniond tool_orientation(const JointVector& joint_angles_rad) const;
  // ∂(tool position in world)/∂q.
  PositionJacobian position_jacobian(const JointVector& joint_angles_rad) const;
  MassMatrix mass_matrix(const JointVector& joint_angles_rad) const;
  // C(q, q̇) q̇: the Coriolis and centrifugal torques.
  JointTorques coriolis_torques(const JointVector& joint_angles_rad,
                                const JointVector& joint_rates_rad_per_s) const;
  // g(q): the torques that hold the arm still against gravity (g = ∂V/∂q).
  JointTorques gravity_torques(const JointVector& joint_angles_rad) const;
  // C(q, q̇) q̇ + g(q) in one recursive Newton-Euler pass.
  JointTorques bias_torques(const JointVector& joint_angles_rad,
                            const JointVector& joint_rates_rad_per_s) const;
  // Tool position, Jacobian and gravity torques together: the controller's tick.
  ArmStatics statics(const JointVector& joint_angles_rad) const;
  // Tool position, Jacobian, mass matrix and bias torques together: the plant's RHS.
  ArmDynamicsTerms dynamics(const JointVector& joint_angles_rad,
                            const JointVector& joint_rates_rad_per_s) const;

 private:
  // Link i with the payload merged into link 4: mass, centre of mass and inertia about it, all
  // in link i's DH frame.
  struct Body {
    double mass_kg = 0.0;
    Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
  };
  // The links at q, in the world frame; every query above starts from these.
  struct Frames {
    std::array<Eigen::Vector3d, kArmJointCount> origin;      // of link i's DH frame
    std::array<Eigen::Vector3d, kArmJointCount> axis;        // joint i's: z of frame i − 1
    std::array<Eigen::Vector3d, kArmJointCount> axis_point;  // origin of frame i − 1
    std::array<Eigen::Vector3d, kArmJointCount> center_of_mass;
    std::array<Eigen::Matrix3d, kArmJointCount> inertia;  // about the centre of mass
    Eigen::Matrix3d tool_rotation;
    Eigen::Vector3d tool_position;
  };

  Frames frames(const JointVector& joint_angles_rad) const;
  PositionJacobian tool_jacobian(const Frames& frames) const;
  // Newton-Euler with q̈ = 0 and the base accelerating up at `gravity_m_per_s2`.
  JointTorques newton_euler(const Frames& frames, const JointVector& joint_rates_rad_per_s,
                            double gravity_m_per_s2) const;
  MassMatrix mass_matrix(const Frames& frames) const;

  Wam4Parameters parameters_;
  std::array<Body, kArmJointCount> bodies_;            // payload merged into link 4
  std::array<Eigen::Matrix3d, kArmJointCount> twist_;  // Rx(α_i) of each DH row
  Eigen::Matrix3d tool_twist_;
};

}  // namespace handover
