#pragma once
// The right-hand side of the two-arm plant: both WAM4 arms' rigid-body dynamics
//   M(q) q̈ + C(q, q̇) q̇ + g(q) = τ − τ_friction(q̇) − Jᵀ F_grasp
// under held controller torques τ, and the object as a point mass (its orientation is not
// needed: nothing in the task turns it) tied to each closed hand's tool point by the grasp's
// spring-damper. State [q1, q̇1, q2, q̇2, object position, object velocity].
#include <array>
#include <limits>

#include "plants/arm/grasp_attachments.hpp"
#include "plants/arm/two_arm_plant_config.hpp"
#include "plants/cvode_integrator.hpp"
#include "robot/arm_model.hpp"

namespace handover {

namespace two_arm_state {
inline constexpr int kArmOffset[2] = {0, 8};  // q_i at kArmOffset[i], q̇_i 4 further on
inline constexpr int kObjectPosition = 16;
inline constexpr int kObjectVelocity = 19;
inline constexpr int kSize = 22;
}  // namespace two_arm_state

class TwoArmDynamics final : public OdeSystem {
 public:
  // The models are the plant's own (true masses).
  TwoArmDynamics(std::array<ArmModel, 2> arms, const TwoArmPlantConfig& config,
                 double object_mass_kg);

  void derivative(double time_s, const double* state, double* derivative) const override;
  // ∂f/∂y without the derivatives of M(q), C(q, q̇) q̇, g(q) and Jᵀ(q): it keeps the stiff parts
  // (grasp springs and dampers, friction slope), which are what CVODE's Newton iteration needs,
  // at the price of one RHS evaluation instead of the 22 of difference quotients.
  bool jacobian(double time_s, const double* state, double* matrix) const override;

  // The force each hand's grasp applies to the object (zero for an open hand).
  std::array<Eigen::Vector3d, 2> grasp_forces_on_object_N(double time_s, const double* state) const;
  // Whether the hands now pull the object off its support: their upward force reaches its weight.
  bool lifts_off_support(double time_s, const double* state) const;

  const ArmModel& arm(int index) const { return arms_[index]; }

  std::array<JointTorques, 2> torques_N_m = {JointTorques::Zero(), JointTorques::Zero()};
  GraspAttachments attachments;
  // When each hand began to close: its grip builds up over the grasp's closing time from then.
  std::array<double, 2> closing_since_s = {-std::numeric_limits<double>::infinity(),
                                           -std::numeric_limits<double>::infinity()};
  // The object rests on a support (at the pick-up point, or where it was let go): alone it does
  // not move; a closed hand can slide it across, and pulls on it until it lifts it off.
  bool on_support = true;

 private:
  struct HandMotion {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
    PositionJacobian jacobian = PositionJacobian::Zero();
  };
  HandMotion hand_motion(int arm, const double* state) const;
  // 0 (open) to 1 (closed): a quintic smoothstep over the closing time.
  std::array<double, 2> grips(double time_s) const;
  bool moves_freely() const { return attachments.any() && !on_support; }
  bool massless() const { return object_mass_kg_ == 0.0; }
  // Object velocity: the state's, or for a massless object in the hands the springs' balance.
  Eigen::Vector3d object_velocity(const std::array<HandMotion, 2>& hands,
                                  const std::array<double, 2>& grip, const double* state) const;
  std::array<Eigen::Vector3d, 2> grasp_forces(const std::array<HandMotion, 2>& hands,
                                              const std::array<double, 2>& grip,
                                              const double* state) const;
  JointTorques friction_torques(int arm, const JointVector& rates_rad_per_s) const;
  JointVector friction_slopes(int arm, const JointVector& rates_rad_per_s) const;
  // ∂F_arm / ∂(k p_other + c v_other), from the hands' grips (see two_arm_dynamics.cpp).
  double force_weight(const std::array<double, 2>& grip, int arm, int other) const;
  bool holds(int arm) const { return arm == 0 ? attachments.wam1 : attachments.wam2; }

  std::array<ArmModel, 2> arms_;
  const TwoArmPlantConfig& config_;
  double object_mass_kg_;
};

}  // namespace handover
