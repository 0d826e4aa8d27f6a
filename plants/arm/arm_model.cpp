#include "plants/arm/arm_model.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <stdexcept>
#include <string>

namespace handover {
namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const Eigen::Vector3d& p = pose.translation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

// KDL's Frame::DH is the standard (distal) convention Rz(θ)·Tz(d)·Tx(a)·Rx(α) of WAM4.md; the
// joint adds Rz(q) in front, so each segment's tip frame is link i's DH frame.
KDL::Frame dh_frame(const DhRow& row) {
  return KDL::Frame::DH(row.a_m, row.alpha_rad, row.d_m, 0.0);
}

// KDL expresses a segment's inertia in its tip frame, which is where WAM4.md gives it.
KDL::RigidBodyInertia to_kdl(const MassProperties& body) {
  const Eigen::Matrix3d& i = body.inertia_about_center_of_mass_kg_m2;
  const Eigen::Vector3d& c = body.center_of_mass_m;
  return KDL::RigidBodyInertia(
      body.mass_kg, KDL::Vector(c.x(), c.y(), c.z()),
      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

// The chain's root is the world frame: a fixed base segment carries the arm's base pose, so
// positions, Jacobians and the gravity vector are all in world coordinates.
KDL::Chain build_chain(const Wam4Parameters& parameters) {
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

void check(int kdl_status, const char* what) {
  if (kdl_status < 0)
    throw std::logic_error(std::string("orocos-kdl failed in ") + what + ", status " +
                           std::to_string(kdl_status));
}

}  // namespace

struct ArmModel::Solvers {
  explicit Solvers(const Wam4Parameters& parameters)
      : chain(build_chain(parameters)),
        forward_kinematics(chain),
        jacobian_solver(chain),
        dynamics(chain, KDL::Vector(0.0, 0.0, -parameters.gravity_m_per_s2)),
        inverse_dynamics(chain, KDL::Vector(0.0, 0.0, -parameters.gravity_m_per_s2)),
        no_external_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}

  // The solvers hold references to `chain`, so it is declared first and never moves.
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive forward_kinematics;
  KDL::ChainJntToJacSolver jacobian_solver;
  KDL::ChainDynParam dynamics;
  KDL::ChainIdSolver_RNE inverse_dynamics;
  KDL::Wrenches no_external_wrenches;
  KDL::JntArray no_accelerations{kArmJointCount};
  KDL::JntArray angles{kArmJointCount};
  KDL::JntArray rates{kArmJointCount};
  KDL::JntArray torques{kArmJointCount};
  KDL::Jacobian jacobian{kArmJointCount};
  KDL::JntSpaceInertiaMatrix mass{kArmJointCount};
  KDL::Frame tool;

  void set_angles(const JointVector& joint_angles_rad) { angles.data = joint_angles_rad; }
};

ArmModel::ArmModel(Wam4Parameters parameters)
    : parameters_(std::move(parameters)), solvers_(std::make_unique<Solvers>(parameters_)) {}

ArmModel::ArmModel(const ArmModel& other) : ArmModel(other.parameters_) {}

ArmModel& ArmModel::operator=(const ArmModel& other) {
  if (this != &other) *this = ArmModel(other.parameters_);
  return *this;
}

ArmModel::ArmModel(ArmModel&& other) noexcept = default;
ArmModel& ArmModel::operator=(ArmModel&& other) noexcept = default;
ArmModel::~ArmModel() = default;

Eigen::Vector3d ArmModel::tool_position_m(const JointVector& joint_angles_rad) const {
  solvers_->set_angles(joint_angles_rad);
  check(solvers_->forward_kinematics.JntToCart(solvers_->angles, solvers_->tool), "JntToCart");
  const KDL::Vector& p = solvers_->tool.p;
  return {p.x(), p.y(), p.z()};
}

Eigen::Quaterniond ArmModel::tool_orientation(const JointVector& joint_angles_rad) const {
  solvers_->set_angles(joint_angles_rad);
  check(solvers_->forward_kinematics.JntToCart(solvers_->angles, solvers_->tool), "JntToCart");
  double x = 0, y = 0, z = 0, w = 1;
  solvers_->tool.M.GetQuaternion(x, y, z, w);
  return Eigen::Quaterniond(w, x, y, z);
}

PositionJacobian ArmModel::position_jacobian(const JointVector& joint_angles_rad) const {
  solvers_->set_angles(joint_angles_rad);
  check(solvers_->jacobian_solver.JntToJac(solvers_->angles, solvers_->jacobian), "JntToJac");
  // KDL's reference point is the tool origin and its axes are the root's (the world's).
  return solvers_->jacobian.data.topRows<3>();
}

MassMatrix ArmModel::mass_matrix(const JointVector& joint_angles_rad) const {
  solvers_->set_angles(joint_angles_rad);
  check(solvers_->dynamics.JntToMass(solvers_->angles, solvers_->mass), "JntToMass");
  return solvers_->mass.data;
}

JointTorques ArmModel::coriolis_torques(const JointVector& joint_angles_rad,
                                        const JointVector& joint_rates_rad_per_s) const {
  solvers_->set_angles(joint_angles_rad);
  solvers_->rates.data = joint_rates_rad_per_s;
  check(solvers_->dynamics.JntToCoriolis(solvers_->angles, solvers_->rates, solvers_->torques),
        "JntToCoriolis");
  return solvers_->torques.data;
}

JointTorques ArmModel::gravity_torques(const JointVector& joint_angles_rad) const {
  solvers_->set_angles(joint_angles_rad);
  check(solvers_->dynamics.JntToGravity(solvers_->angles, solvers_->torques), "JntToGravity");
  return solvers_->torques.data;
}

JointTorques ArmModel::bias_torques(const JointVector& joint_angles_rad,
                                    const JointVector& joint_rates_rad_per_s) const {
  solvers_->set_angles(joint_angles_rad);
  solvers_->rates.data = joint_rates_rad_per_s;
  check(solvers_->inverse_dynamics.CartToJnt(solvers_->angles, solvers_->rates,
                                             solvers_->no_accelerations,
                                             solvers_->no_external_wrenches, solvers_->torques),
        "CartToJnt");
  return solvers_->torques.data;
}

}  // namespace handover
