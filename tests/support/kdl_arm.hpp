#pragma once
// An independent reference for ArmModel: the same WAM4 parameters as an orocos-kdl chain, with
// KDL's own solvers (forward kinematics, Jacobian, ChainDynParam, recursive Newton-Euler).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <stdexcept>
#include <string>

#include "robot/arm_model.hpp"

namespace handover::testing {

inline KDL::Frame to_kdl(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const Eigen::Vector3d& p = pose.translation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

// KDL's Frame::DH is the standard convention Rz(θ)·Tz(d)·Tx(a)·Rx(α) of docs/wam4.md; the joint
// adds Rz(q) in front, so each segment's tip frame is link i's DH frame, where docs/wam4.md gives
// its centre of mass and its inertia about it (KDL's RigidBodyInertia takes the same).
inline KDL::Frame dh_frame(const DhRow& row) {
  return KDL::Frame::DH(row.a_m, row.alpha_rad, row.d_m, 0.0);
}

inline KDL::RigidBodyInertia to_kdl(const MassProperties& body) {
  const Eigen::Matrix3d& i = body.inertia_about_center_of_mass_kg_m2;
  const Eigen::Vector3d& c = body.center_of_mass_m;
  return KDL::RigidBodyInertia(
      body.mass_kg, KDL::Vector(c.x(), c.y(), c.z()),
      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

// Rooted in the world frame: a fixed base segment carries the arm's base pose; the payload is a
// fixed tool segment of its own.
inline KDL::Chain build_chain(const Wam4Parameters& parameters) {
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed), to_kdl(parameters.base_in_world)));
  for (int i = 0; i < kArmJointCount; ++i) {
    const ArmJoint& joint = parameters.joints[i];
    chain.addSegment(KDL::Segment("link" + std::to_string(i + 1), KDL::Joint(KDL::Joint::RotZ),
                                  dh_frame(joint.dh), to_kdl(joint.link)));
  }
  chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::Fixed), dh_frame(parameters.tool),
                                to_kdl(parameters.payload)));
  return chain;
}

inline void check(int kdl_status, const char* what) {
  if (kdl_status < 0)
    throw std::logic_error(std::string("orocos-kdl failed in ") + what + ", status " +
                           std::to_string(kdl_status));
}

// Not copyable: KDL's solvers keep references to the chain.
class KdlArm {
 public:
  explicit KdlArm(const Wam4Parameters& parameters)
      : chain_(build_chain(parameters)),
        forward_kinematics_(chain_),
        jacobian_solver_(chain_),
        dynamics_(chain_, KDL::Vector(0.0, 0.0, -parameters.gravity_m_per_s2)),
        inverse_dynamics_(chain_, KDL::Vector(0.0, 0.0, -parameters.gravity_m_per_s2)) {}
  KdlArm(const KdlArm&) = delete;
  KdlArm& operator=(const KdlArm&) = delete;

  Eigen::Isometry3d tool_pose(const JointVector& q) {
    KDL::Frame tool;
    check(forward_kinematics_.JntToCart(joints(q), tool), "JntToCart");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose.linear()(r, c) = tool.M(r, c);
      pose.translation()(r) = tool.p(r);
    }
    return pose;
  }
  // KDL's reference point is the tool origin and its axes are the root's (the world's).
  PositionJacobian position_jacobian(const JointVector& q) {
    KDL::Jacobian jacobian(kArmJointCount);
    check(jacobian_solver_.JntToJac(joints(q), jacobian), "JntToJac");
    return jacobian.data.topRows<3>();
  }
  MassMatrix mass_matrix(const JointVector& q) {
    KDL::JntSpaceInertiaMatrix mass(kArmJointCount);
    check(dynamics_.JntToMass(joints(q), mass), "JntToMass");
    return mass.data;
  }
  JointTorques coriolis_torques(const JointVector& q, const JointVector& rates) {
    KDL::JntArray torques(kArmJointCount);
    check(dynamics_.JntToCoriolis(joints(q), joints(rates), torques), "JntToCoriolis");
    return torques.data;
  }
  JointTorques gravity_torques(const JointVector& q) {
    KDL::JntArray torques(kArmJointCount);
    check(dynamics_.JntToGravity(joints(q), torques), "JntToGravity");
    return torques.data;
  }
  JointTorques bias_torques(const JointVector& q, const JointVector& rates) {
    KDL::JntArray torques(kArmJointCount);
    const KDL::Wrenches no_wrenches(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    check(inverse_dynamics_.CartToJnt(joints(q), joints(rates), KDL::JntArray(kArmJointCount),
                                      no_wrenches, torques),
          "CartToJnt");
    return torques.data;
  }

 private:
  static KDL::JntArray joints(const JointVector& values) {
    KDL::JntArray array(kArmJointCount);
    array.data = values;
    return array;
  }

  KDL::Chain chain_;  // the solvers hold references to it, so it is declared first
  KDL::ChainFkSolverPos_recursive forward_kinematics_;
  KDL::ChainJntToJacSolver jacobian_solver_;
  KDL::ChainDynParam dynamics_;
  KDL::ChainIdSolver_RNE inverse_dynamics_;
};

}  // namespace handover::testing
