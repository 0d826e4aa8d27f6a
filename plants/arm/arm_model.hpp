#pragma once
// Kinematics and rigid-body dynamics of one WAM4 in the world frame, through orocos-kdl:
// tool position, position Jacobian, and the terms of M(q) q̈ + C(q, q̇) q̇ + g(q) = τ.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "plants/arm/wam4_model.hpp"

namespace handover {

using PositionJacobian = Eigen::Matrix<double, 3, kArmJointCount>;
using MassMatrix = Eigen::Matrix<double, kArmJointCount, kArmJointCount>;

// Holds the KDL chain and solvers, built once, so calls do not allocate. The solvers keep
// scratch space, so one ArmModel must not be used by two threads at once: give each thread
// its own copy (copying rebuilds the solvers from the parameters; it is cheap).
class ArmModel {
 public:
  explicit ArmModel(Wam4Parameters parameters);
  ArmModel(const ArmModel& other);
  ArmModel& operator=(const ArmModel& other);
  ArmModel(ArmModel&& other) noexcept;
  ArmModel& operator=(ArmModel&& other) noexcept;
  ~ArmModel();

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
  // C(q, q̇) q̇ + g(q) in one recursive Newton-Euler pass: what a simulator needs every step.
  JointTorques bias_torques(const JointVector& joint_angles_rad,
                            const JointVector& joint_rates_rad_per_s) const;

 private:
  struct Solvers;
  Wam4Parameters parameters_;
  std::unique_ptr<Solvers> solvers_;
};

}  // namespace handover
