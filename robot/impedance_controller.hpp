#pragma once
// The impedance controller of the paper's Sec. 3.1, on the compound state a = [x, y, z, q3]:
//   τ = g(q) − Jₐᵀ (K_p (a − a_d) + K_d (ȧ − ȧ_d)),   Jₐ = [∂x/∂q ; ∂q3/∂q],
// saturated at the joint torque limits: a pure function, and ArmController, the controller
// object the simulated arm, the Bullet plant and the real driver share.
#include <Eigen/Core>
#include <string>

#include "core/config_schema.hpp"
#include "core/trajectory.hpp"
#include "robot/arm_model.hpp"

namespace handover {

// a_d and ȧ_d. With zero rates the damping acts on ȧ alone, as the paper prints it.
struct CompoundSetPoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // tool position in the world
  double q3_rad = 0.0;
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double q3_rate_rad_per_s = 0.0;
};

// K_p and K_d, diagonal, per axis of a.
struct ImpedanceGains {
  Eigen::Vector3d stiffness_N_per_m = Eigen::Vector3d::Constant(500.0);
  Eigen::Vector3d damping_N_s_per_m = Eigen::Vector3d::Constant(50.0);
  double q3_stiffness_N_m_per_rad = 10.0;
  double q3_damping_N_m_s_per_rad = 2.0;

  Eigen::Vector4d stiffness() const;  // diag(K_p) over a = [x, y, z, q3]
  Eigen::Vector4d damping() const;    // diag(K_d)
};

struct ImpedanceControllerConfig {
  ImpedanceGains gains;
  // The controller's model has every mass this many times the plant's: its gravity
  // compensation is off by (scale − 1) of the arm's weight torques.
  double model_mass_scale = 1.0;
};

const ConfigSchema<ImpedanceControllerConfig>& impedance_controller_config_schema();
ImpedanceControllerConfig load_impedance_controller_config(const std::string& path);

// Jₐ: the position Jacobian stacked with the row that selects q3.
Eigen::Matrix4d compound_jacobian(const PositionJacobian& position_jacobian);

// `controller_model` is what the controller believes, which may differ from the plant.
JointTorques impedance_torques(const ArmModel& controller_model,
                               const JointVector& joint_angles_rad,
                               const JointVector& joint_rates_rad_per_s,
                               const CompoundSetPoint& set_point, const ImpedanceGains& gains);

// a_d and ȧ_d of an arm's set-point trajectory at `time_s`.
CompoundSetPoint compound_set_point(const Trajectory& set_points, double time_s);

// One arm's impedance controller as it runs on the robot, the one object the simulated arm, the
// Bullet arm and the real driver all call: the arm model it believes (the plant's, its masses
// scaled by `model_mass_scale`) and its gains. tick() allocates nothing (500 Hz, real time).
class ArmController {
 public:
  ArmController(const Wam4Parameters& arm, const ImpedanceControllerConfig& config);

  // The torques at `time_s` from the encoder readings, for the set point then.
  JointTorques tick(const Trajectory& set_points, const JointVector& joint_angles_rad,
                    const JointVector& joint_rates_rad_per_s, double time_s) const;

  const ArmModel& model() const { return model_; }
  const ImpedanceGains& gains() const { return gains_; }

 private:
  ArmModel model_;
  ImpedanceGains gains_;
};

}  // namespace handover
