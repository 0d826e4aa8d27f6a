#include "plants/arm/two_arm_dynamics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace handover {
namespace {

using namespace two_arm_state;

Eigen::Map<const JointVector> angles(const double* state, int arm) {
  return Eigen::Map<const JointVector>(state + kArmOffset[arm]);
}
Eigen::Map<const JointVector> rates(const double* state, int arm) {
  return Eigen::Map<const JointVector>(state + kArmOffset[arm] + kArmJointCount);
}

// C² at both ends, so the grip's build-up needs no integrator restart when it completes.
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

}  // namespace

TwoArmDynamics::TwoArmDynamics(std::array<ArmModel, 2> arms, const TwoArmPlantConfig& config,
                               double object_mass_kg)
    : arms_(std::move(arms)), config_(config), object_mass_kg_(object_mass_kg) {}

TwoArmDynamics::HandMotion TwoArmDynamics::hand_motion(int arm, const double* state) const {
  HandMotion hand;
  if (holds(arm)) {  // an open hand feels no force, so its motion is not needed
    hand.jacobian = arms_[arm].position_jacobian(angles(state, arm));
    hand.position_m = arms_[arm].tool_position_m(angles(state, arm));
    hand.velocity_m_per_s = hand.jacobian * rates(state, arm);
  }
  return hand;
}

std::array<double, 2> TwoArmDynamics::grips(double time_s) const {
  std::array<double, 2> grip{};
  for (int arm = 0; arm < 2; ++arm)
    if (holds(arm))
      grip[arm] = smoothstep((time_s - closing_since_s[arm]) / config_.grasp.closing_time_s);
  return grip;
}

Eigen::Vector3d TwoArmDynamics::object_velocity(const std::array<HandMotion, 2>& hands,
                                                const std::array<double, 2>& grip,
                                                const double* state) const {
  if (!moves_freely() || !massless()) return Eigen::Vector3d(state + kObjectVelocity);
  // Σ f_i [k (p_i − x) + c (v_i − ẋ)] = 0 over the hands (f_i their grips), solved for ẋ.
  const GraspCompliance& grasp = config_.grasp;
  const Eigen::Vector3d position(state + kObjectPosition);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total_grip = 0.0;
  for (int arm = 0; arm < 2; ++arm) {
    sum += grip[arm] *
           (hands[arm].velocity_m_per_s +
            grasp.stiffness_N_per_m / grasp.damping_N_s_per_m * (hands[arm].position_m - position));
    total_grip += grip[arm];
  }
  return total_grip > 0.0 ? Eigen::Vector3d(sum / total_grip) : Eigen::Vector3d::Zero();
}

std::array<Eigen::Vector3d, 2> TwoArmDynamics::grasp_forces(const std::array<HandMotion, 2>& hands,
                                                            const std::array<double, 2>& grip,
                                                            const double* state) const {
  const GraspCompliance& grasp = config_.grasp;
  const Eigen::Vector3d position(state + kObjectPosition);
  const Eigen::Vector3d velocity = object_velocity(hands, grip, state);
  std::array<Eigen::Vector3d, 2> forces = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int arm = 0; arm < 2; ++arm)
    if (holds(arm))
      forces[arm] =
          grip[arm] * (grasp.stiffness_N_per_m * (hands[arm].position_m - position) +
                       grasp.damping_N_s_per_m * (hands[arm].velocity_m_per_s - velocity));
  return forces;
}

std::array<Eigen::Vector3d, 2> TwoArmDynamics::grasp_forces_on_object_N(double time_s,
                                                                        const double* state) const {
  return grasp_forces({hand_motion(0, state), hand_motion(1, state)}, grips(time_s), state);
}

bool TwoArmDynamics::lifts_off_support(double time_s, const double* state) const {
  if (!on_support || !attachments.any()) return false;
  if (massless()) return true;
  const auto forces = grasp_forces_on_object_N(time_s, state);
  return forces[0].z() + forces[1].z() >= object_mass_kg_ * arms_[0].parameters().gravity_m_per_s2;
}

// Joint friction, viscous plus a tanh-smoothed Coulomb term that keeps the RHS differentiable.
JointTorques TwoArmDynamics::friction_torques(int arm, const JointVector& rates_rad_per_s) const {
  JointTorques friction;
  const double smoothing = config_.effects.coulomb_smoothing_rad_per_s;
  for (int j = 0; j < kArmJointCount; ++j) {
    const ArmJoint& joint = arms_[arm].parameters().joints[j];
    friction(j) = joint.viscous_friction_N_m_s_per_rad * rates_rad_per_s(j) +
                  joint.coulomb_friction_N_m * std::tanh(rates_rad_per_s(j) / smoothing);
  }
  return friction;
}

JointVector TwoArmDynamics::friction_slopes(int arm, const JointVector& rates_rad_per_s) const {
  JointVector slopes;
  const double smoothing = config_.effects.coulomb_smoothing_rad_per_s;
  for (int j = 0; j < kArmJointCount; ++j) {
    const ArmJoint& joint = arms_[arm].parameters().joints[j];
    const double c = std::cosh(rates_rad_per_s(j) / smoothing);
    slopes(j) =
        joint.viscous_friction_N_m_s_per_rad + joint.coulomb_friction_N_m / (smoothing * c * c);
  }
  return slopes;
}

// With u_j = k p_j + c v_j: an object with mass or on its support gives F_i = f_i u_i + (terms
// in the object's own state); a massless one in the hands F_i = f_i (u_i − Σ_j f_j u_j / Σ f),
// so one hand feels nothing and two pull on each other.
double TwoArmDynamics::force_weight(const std::array<double, 2>& grip, int arm, int other) const {
  if (!massless() || !moves_freely()) return arm == other ? grip[arm] : 0.0;
  const double total = grip[0] + grip[1];
  if (total == 0.0) return 0.0;
  return grip[arm] * ((arm == other ? 1.0 : 0.0) - grip[other] / total);
}

void TwoArmDynamics::derivative(double time_s, const double* state, double* derivative) const {
  std::array<ArmDynamicsTerms, 2> terms;
  std::array<HandMotion, 2> hands;
  for (int arm = 0; arm < 2; ++arm) {
    terms[arm] = arms_[arm].dynamics(angles(state, arm), rates(state, arm));
    if (holds(arm))
      hands[arm] = {terms[arm].tool_position_m, terms[arm].position_jacobian * rates(state, arm),
                    terms[arm].position_jacobian};
  }
  const std::array<double, 2> grip = grips(time_s);
  const std::array<Eigen::Vector3d, 2> forces = grasp_forces(hands, grip, state);

  for (int arm = 0; arm < 2; ++arm) {
    const JointVector q_rate = rates(state, arm);
    JointTorques net =
        torques_N_m[arm] - terms[arm].bias_torques_N_m - friction_torques(arm, q_rate);
    // The object pulls the hand back with the reaction of the grasp force, through Jᵀ.
    if (holds(arm)) net -= hands[arm].jacobian.transpose() * forces[arm];
    Eigen::Map<JointVector>(derivative + kArmOffset[arm]) = q_rate;
    Eigen::Map<JointVector>(derivative + kArmOffset[arm] + kArmJointCount) =
        terms[arm].mass_matrix.llt().solve(net);
  }

  Eigen::Map<Eigen::Vector3d> position_rate(derivative + kObjectPosition);
  Eigen::Map<Eigen::Vector3d> acceleration(derivative + kObjectVelocity);
  position_rate.setZero();
  acceleration.setZero();
  if (!attachments.any() || (massless() && on_support)) return;  // at rest on its support
  position_rate = object_velocity(hands, grip, state);
  if (!massless()) {
    acceleration = (forces[0] + forces[1]) / object_mass_kg_;
    acceleration.z() -= arms_[0].parameters().gravity_m_per_s2;
  }
  // On its support the object carries none of its weight: a hand can slide it, not sink it.
  if (on_support) position_rate.z() = acceleration.z() = 0.0;
}

bool TwoArmDynamics::jacobian(double time_s, const double* state, double* matrix) const {
  Eigen::Map<Eigen::Matrix<double, kSize, kSize>> jacobian(matrix);
  jacobian.setZero();
  const GraspCompliance& grasp = config_.grasp;
  const std::array<double, 2> grip = grips(time_s);
  std::array<PositionJacobian, 2> hand_jacobians;
  for (int arm = 0; arm < 2; ++arm)
    hand_jacobians[arm] =
        holds(arm) ? arms_[arm].position_jacobian(angles(state, arm)) : PositionJacobian::Zero();
  const bool object_terms = attachments.any() && !massless();
  for (int arm = 0; arm < 2; ++arm) {
    const int q = kArmOffset[arm], rate = q + kArmJointCount;
    jacobian.block<kArmJointCount, kArmJointCount>(q, rate).setIdentity();
    const Eigen::LLT<MassMatrix> mass(arms_[arm].mass_matrix(angles(state, arm)));
    const Eigen::Matrix<double, kArmJointCount, 3> lever =
        mass.solve(hand_jacobians[arm].transpose());  // M⁻¹ Jᵀ
    jacobian.block<kArmJointCount, kArmJointCount>(rate, rate) =
        -mass.solve(MassMatrix(friction_slopes(arm, rates(state, arm)).asDiagonal()));
    for (int other = 0; other < 2; ++other) {
      const double weight = force_weight(grip, arm, other);
      if (weight == 0.0) continue;
      const int other_q = kArmOffset[other], other_rate = other_q + kArmJointCount;
      jacobian.block<kArmJointCount, kArmJointCount>(rate, other_q) -=
          weight * grasp.stiffness_N_per_m * lever * hand_jacobians[other];
      jacobian.block<kArmJointCount, kArmJointCount>(rate, other_rate) -=
          weight * grasp.damping_N_s_per_m * lever * hand_jacobians[other];
    }
    if (object_terms) {
      jacobian.block<kArmJointCount, 3>(rate, kObjectPosition) =
          grip[arm] * grasp.stiffness_N_per_m * lever;
      jacobian.block<kArmJointCount, 3>(rate, kObjectVelocity) =
          grip[arm] * grasp.damping_N_s_per_m * lever;
    }
  }
  if (!attachments.any()) return true;
  const double total_grip = grip[0] + grip[1];
  if (object_terms) {
    jacobian.block<3, 3>(kObjectPosition, kObjectVelocity).setIdentity();
    const double per_kg = 1.0 / object_mass_kg_;
    for (int arm = 0; arm < 2; ++arm) {
      const int q = kArmOffset[arm];
      jacobian.block<3, kArmJointCount>(kObjectVelocity, q) =
          per_kg * grip[arm] * grasp.stiffness_N_per_m * hand_jacobians[arm];
      jacobian.block<3, kArmJointCount>(kObjectVelocity, q + kArmJointCount) =
          per_kg * grip[arm] * grasp.damping_N_s_per_m * hand_jacobians[arm];
    }
    jacobian.block<3, 3>(kObjectVelocity, kObjectPosition) =
        -total_grip * per_kg * grasp.stiffness_N_per_m * Eigen::Matrix3d::Identity();
    jacobian.block<3, 3>(kObjectVelocity, kObjectVelocity) =
        -total_grip * per_kg * grasp.damping_N_s_per_m * Eigen::Matrix3d::Identity();
    if (on_support) {
      jacobian.row(kObjectPosition + 2).setZero();
      jacobian.row(kObjectVelocity + 2).setZero();
    }
    return true;
  }
  if (total_grip == 0.0 || on_support) return true;
  // Massless: ẋ = Σ f_i (J_i q̇_i + (k/c)(p_i − x)) / Σ f.
  const double rate_per_m = grasp.stiffness_N_per_m / grasp.damping_N_s_per_m;
  for (int arm = 0; arm < 2; ++arm) {
    const int q = kArmOffset[arm];
    const double share = grip[arm] / total_grip;
    jacobian.block<3, kArmJointCount>(kObjectPosition, q) =
        share * rate_per_m * hand_jacobians[arm];
    jacobian.block<3, kArmJointCount>(kObjectPosition, q + kArmJointCount) =
        share * hand_jacobians[arm];
  }
  jacobian.block<3, 3>(kObjectPosition, kObjectPosition) =
      -rate_per_m * Eigen::Matrix3d::Identity();
  return true;
}

}  // namespace handover
