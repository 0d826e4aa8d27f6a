#include <gtest/gtest.h>

#include "robot/impedance_controller.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

ArmModel load_arm(const std::string& name) {
  return ArmModel(load_wam4_parameters(kConfigDir + "/arm_" + name + ".yaml"));
}

const JointVector kPose(0.3, 0.6, -0.2, 1.6);
const JointVector kRates(0.2, -0.1, 0.3, 0.1);

CompoundSetPoint set_point_at(const ArmModel& model, const JointVector& q) {
  CompoundSetPoint set_point;
  set_point.position_m = model.tool_position_m(q);
  set_point.q3_rad = q(2);
  return set_point;
}

TEST(ImpedanceController, OnTheSetPointAndStillItOnlyCompensatesGravity) {
  const ArmModel model = load_arm("wam1");
  const JointTorques torques = impedance_torques(model, kPose, JointVector::Zero(),
                                                 set_point_at(model, kPose), ImpedanceGains{});
  EXPECT_LT((torques - model.gravity_torques(kPose)).norm(), 1e-12);
}

// Jₐ by central differences of the forward kinematics (not position_jacobian, not
// compound_jacobian), and its last row written out: q3 is joint 3.
Eigen::Matrix4d compound_jacobian_by_differences(const ArmModel& model, const JointVector& q) {
  Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    JointVector plus = q, minus = q;
    plus(j) += h;
    minus(j) -= h;
    jacobian.block<3, 1>(0, j) =
        (model.tool_position_m(plus) - model.tool_position_m(minus)) / (2.0 * h);
  }
  jacobian(3, 2) = 1.0;
  return jacobian;
}

TEST(ImpedanceController, SpringAndDamperActThroughTheCompoundJacobian) {
  const ArmModel model = load_arm("wam1");
  const ImpedanceGains gains;
  CompoundSetPoint set_point = set_point_at(model, kPose);
  set_point.position_m += Eigen::Vector3d(0.01, -0.02, 0.005);
  set_point.q3_rad += 0.05;
  set_point.velocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.02);
  set_point.q3_rate_rad_per_s = 0.3;  // ȧ_d's twist rate: the damper acts on ȧ − ȧ_d in q3 too
  const Eigen::Matrix4d jacobian = compound_jacobian_by_differences(model, kPose);
  Eigen::Vector4d error, rate_error;
  error << model.tool_position_m(kPose) - set_point.position_m, kPose(2) - set_point.q3_rad;
  rate_error = jacobian * kRates;
  rate_error.head<3>() -= set_point.velocity_m_per_s;
  rate_error(3) -= set_point.q3_rate_rad_per_s;
  // τ = g − Jₐᵀ (K_p (a − a_d) + K_d (ȧ − ȧ_d)), paper Sec. 3.1, with the shipped gains typed in.
  const JointTorques expected =
      model.gravity_torques(kPose) -
      jacobian.transpose() * (Eigen::Vector4d(500, 500, 500, 10).cwiseProduct(error) +
                              Eigen::Vector4d(50, 50, 50, 2).cwiseProduct(rate_error));
  // Central differences are accurate to about h² · |∂³x/∂q³| ≈ 1e-12 m/rad: far below 1e-6 N·m.
  EXPECT_LT((impedance_torques(model, kPose, kRates, set_point, gains) - expected).norm(), 1e-6);
  EXPECT_LT((compound_jacobian(model.position_jacobian(kPose)) - jacobian).norm(), 1e-8);
  // A twist error alone moves only joint 3.
  CompoundSetPoint twisted = set_point_at(model, kPose);
  twisted.q3_rad += 0.1;
  const JointTorques twist_only =
      impedance_torques(model, kPose, JointVector::Zero(), twisted, gains) -
      model.gravity_torques(kPose);
  EXPECT_LT((twist_only - JointVector(0, 0, 1.0, 0)).norm(), 1e-12);  // 10 N·m/rad × 0.1 rad
}

TEST(ImpedanceController, SaturatesAtTheTorqueLimits) {
  const ArmModel model = load_arm("wam2");
  CompoundSetPoint far = set_point_at(model, kPose);
  far.position_m += Eigen::Vector3d(0.5, 0.5, -0.5);
  const JointTorques torques = impedance_torques(model, kPose, kRates, far, ImpedanceGains{});
  const JointTorques limits = model.parameters().torque_limits_N_m();
  EXPECT_TRUE((torques.cwiseAbs().array() <= limits.array()).all());
  EXPECT_EQ(torques.cwiseAbs().cwiseQuotient(limits).maxCoeff(), 1.0);
}

TEST(ImpedanceController, UsesTheControllersOwnModel) {
  const Wam4Parameters plant = load_wam4_parameters(kConfigDir + "/arm_wam1.yaml");
  const ArmModel heavier(with_scaled_masses(plant, 1.03));
  const JointTorques torques = impedance_torques(heavier, kPose, JointVector::Zero(),
                                                 set_point_at(heavier, kPose), ImpedanceGains{});
  EXPECT_LT((torques - 1.03 * ArmModel(plant).gravity_torques(kPose)).norm(), 1e-12);
}

TEST(ImpedanceController, ShippedConfigHasTheDocumentedGains) {
  const ImpedanceControllerConfig config =
      load_impedance_controller_config(kConfigDir + "/impedance_controller.yaml");
  EXPECT_EQ(config.gains.stiffness(), Eigen::Vector4d(500, 500, 500, 10));
  EXPECT_EQ(config.gains.damping(), Eigen::Vector4d(50, 50, 50, 2));
  EXPECT_EQ(config.model_mass_scale, 1.03);
  const ConfigMap typo = ConfigMap::load_text(
      "stiffness_N_per_m: [1, 1, 1]\ndamping_N_s_per_m: [1, 1, 1]\nq3_stiffness_N_m_per_rad: 1\n"
      "q3_damping_N_m_s_per_rad: 1\nmodel_mass_scale: 1\nstifness: 2\n",
      "gains.yaml");
  try {
    impedance_controller_config_schema().read(typo);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "gains.yaml:6: field 'stifness': unknown key");
  }
}

// The closed loop of item 6: constant set point, no friction, exact gravity compensation.
// With V = ½ eᵀ K_p e, dE/dt = −ȧᵀ K_d ȧ ≤ 0 for E = ½ q̇ᵀ M q̇ + V (using Ṁ − 2C skew).
class ClosedLoop {
 public:
  using State = Eigen::Matrix<double, 8, 1>;
  ClosedLoop(ArmModel model, CompoundSetPoint set_point)
      : model_(std::move(model)), set_point_(set_point) {}

  JointTorques control(const State& state) const {
    return impedance_torques(model_, state.head<4>(), state.tail<4>(), set_point_, gains_);
  }
  State derivative(const State& state, const JointTorques& torques) const {
    const JointVector q = state.head<4>(), rates = state.tail<4>();
    State result;
    result << rates, model_.mass_matrix(q).ldlt().solve(
                         torques - model_.coriolis_torques(q, rates) - model_.gravity_torques(q));
    return result;
  }
  // One RK4 step; the torque is recomputed at every stage unless `held` gives it.
  State step(const State& state, double step_s, const JointTorques* held) const {
    auto f = [&](const State& x) { return derivative(x, held ? *held : control(x)); };
    const State k1 = f(state), k2 = f(state + 0.5 * step_s * k1), k3 = f(state + 0.5 * step_s * k2),
                k4 = f(state + step_s * k3);
    return state + step_s / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Eigen::Vector4d error(const State& state) const {
    Eigen::Vector4d e;
    e << model_.tool_position_m(state.head<4>()) - set_point_.position_m,
        state(2) - set_point_.q3_rad;
    return e;
  }
  double energy_J(const State& state) const {
    const JointVector q = state.head<4>(), rates = state.tail<4>();
    const Eigen::Vector4d e = error(state);
    return 0.5 * rates.dot(model_.mass_matrix(q) * rates) +
           0.5 * e.dot(gains_.stiffness().cwiseProduct(e));
  }

 private:
  ArmModel model_;
  CompoundSetPoint set_point_;
  ImpedanceGains gains_;
};

// 3.5 cm and 0.1 rad of q3 off the set point, moving. Far larger errors saturate J3 and J4
// (15 N·m): K_p = 500 N/m on a 0.4 m forearm gives 7.5 N·m per 3.5 cm.
ClosedLoop::State start_near(const ArmModel& model, const CompoundSetPoint& set_point) {
  ClosedLoop::State state;
  state << initial_joint_angles(model, set_point.position_m + Eigen::Vector3d(-0.02, 0.02, -0.02),
                                set_point.q3_rad + 0.1, JointVector(0, 0.5, 0, 1.5)),
      0.05, -0.1, 0.2, 0.1;
  return state;
}

TEST(ImpedanceController, ClosedLoopEnergyNeverRisesAndTheArmSettles) {
  const ArmModel model = load_arm("wam1");
  CompoundSetPoint set_point;
  set_point.position_m = Eigen::Vector3d(0.5, 0.0, 0.4);
  const ClosedLoop loop(model, set_point);
  ClosedLoop::State state = start_near(model, set_point);
  double energy = loop.energy_J(state);
  const double start_J = energy;
  double worst_rise_J = 0.0;
  const double step_s = 5e-4;
  for (int k = 0; k < 16000; ++k) {  // 8 s, torque recomputed continuously
    const JointTorques torques = loop.control(state);
    ASSERT_TRUE((torques.cwiseAbs().array() < model.parameters().torque_limits_N_m().array()).all())
        << "t = " << k * step_s << " s, torques " << torques.transpose();
    state = loop.step(state, step_s, nullptr);
    const double next = loop.energy_J(state);
    worst_rise_J = std::max(worst_rise_J, next - energy);
    energy = next;
  }
  EXPECT_LT(worst_rise_J, 1e-9 * start_J);
  EXPECT_LT(energy, 1e-8 * start_J);
  EXPECT_LT(loop.error(state).head<3>().norm(), 1e-5);
  EXPECT_LT(std::abs(loop.error(state)(3)), 1e-5);
}

TEST(ImpedanceController, ClosedLoopAtTheRobotsRateAlsoSettles) {
  const ArmModel model = load_arm("wam2");
  CompoundSetPoint set_point;
  set_point.position_m = Eigen::Vector3d(0.51, 0.0, 0.4);  // WAM2's hand-over set point
  const ClosedLoop loop(model, set_point);
  ClosedLoop::State state = start_near(model, set_point);
  const double start_J = loop.energy_J(state);
  double energy = start_J, worst_rise_J = 0.0;
  for (int period = 0; period < 4000; ++period) {  // 8 s at 500 Hz, torque held for 2 ms
    const JointTorques held = loop.control(state);
    for (int k = 0; k < 4; ++k) state = loop.step(state, 5e-4, &held);
    const double next = loop.energy_J(state);
    worst_rise_J = std::max(worst_rise_J, next - energy);
    energy = next;
  }
  // Holding the torque over a period can feed in a little energy; far less than damping removes.
  EXPECT_LT(worst_rise_J, 1e-3 * start_J);
  EXPECT_LT(loop.error(state).head<3>().norm(), 1e-5);
  EXPECT_LT(std::abs(loop.error(state)(3)), 1e-5);
}

}  // namespace
}  // namespace handover
