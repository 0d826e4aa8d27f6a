#include <gtest/gtest.h>

#include <cmath>

#include "plants/arm/two_arm_plant.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
const Eigen::Vector3d kHandOver_m(0.40, 0.0, 0.35);  // task_arm.yaml's hand-over point

TwoArmPlantConfig shipped_config() {
  return TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml");
}

// No friction, exact gravity compensation, exact encoders, no sensor noise.
TwoArmPlantConfig ideal_config(double stiffness_N_per_m = 500.0) {
  TwoArmPlantConfig config = shipped_config();
  for (Wam4Parameters* arm : {&config.wam1, &config.wam2})
    for (ArmJoint& joint : arm->joints) {
      joint.viscous_friction_N_m_s_per_rad = 0.0;
      joint.coulomb_friction_N_m = 0.0;
      joint.encoder_counts_per_rad = 1e9;
    }
  config.controller.model_mass_scale = 1.0;
  config.controller.gains.stiffness_N_per_m = Eigen::Vector3d::Constant(stiffness_N_per_m);
  config.effects.encoder_offset_sigma_rad = 0.0;
  config.noise = {0.0, 0.0};
  return config;
}

// Both set points hold still, except WAM2's, which moves by `move_m` over [move_start_s,
// move_end_s] (and WAM1's too when `both_move`); no hand commands, so the mode stays.
Task moving_task(GraspMode mode, const Eigen::Vector3d& move_m, double move_start_s,
                 double move_end_s, double duration_s, bool both_move) {
  Task task;
  const Eigen::Vector3d end = kHandOver_m + move_m;
  std::vector<Waypoint> waypoints = {{0.0, kHandOver_m, 0.0}};
  if (move_start_s > 0.0) waypoints.push_back({move_start_s, kHandOver_m, 0.0});
  waypoints.push_back({move_end_s, end, 0.0});
  task.plan.wam2 = Trajectory(waypoints);
  task.plan.wam1 = both_move ? task.plan.wam2 : Trajectory({{0.0, kHandOver_m, 0.0}});
  task.scenario.initial_mode = mode;
  task.plan.duration_s = duration_s;
  return task;
}

struct Recording {
  std::vector<double> time_s;
  std::vector<TwoArmSnapshot> truth;
};

Recording run(const TwoArmPlant& plant, const Task& task, double object_mass_kg, double period_s) {
  Recording result;
  auto state = plant.start(task, {object_mass_kg, 1, 0});
  const long steps = std::lround(task.plan.duration_s / period_s);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) plant.advance(*state, task.plan, k * period_s);
    result.time_s.push_back(k * period_s);
    result.truth.push_back(plant.snapshot(*state));
  }
  return result;
}

// ½ q̇ᵀ M q̇ + ½ eᵀ K_p e on a = [x, y, z, q3]: the storage function of the impedance law under
// exact gravity compensation.
double energy_J(const ArmModel& arm, const ImpedanceGains& gains, const SetPoint& set_point,
                const JointVector& q, const JointVector& q_rate) {
  Eigen::Vector4d error;
  error.head<3>() = arm.tool_position_m(q) - set_point.position_m;
  error(3) = q(2) - set_point.q3_rad;
  return 0.5 * q_rate.dot(arm.mass_matrix(q) * q_rate) +
         0.5 * error.dot(gains.stiffness().cwiseProduct(error));
}

TEST(TwoArmPlant, ImpedanceEnergyNeverGrowsUnderConstantSetPoints) {
  const TwoArmPlant plant(ideal_config());
  // WAM2's set point jumps 5 cm in 0.2 s, then holds: from 0.2 s on the arm is released with
  // energy in its spring and must only lose it.
  const Task task = moving_task(GraspMode::empty, {0.03, 0.0, 0.04}, 0.0, 0.2, 6.0, false);
  const Recording result = run(plant, task, 0.0, 0.01);
  const ArmModel wam2(plant.config().wam2);
  const SetPoint held = task.plan.wam2.sample(1.0);
  double previous = std::numeric_limits<double>::infinity(), start = 0.0;
  for (size_t k = 0; k < result.time_s.size(); ++k) {
    if (result.time_s[k] < 0.2) continue;
    const double energy =
        energy_J(wam2, plant.config().controller.gains, held, result.truth[k].joint_angles_rad[1],
                 result.truth[k].joint_rates_rad_per_s[1]);
    if (start == 0.0) start = energy;
    // ZOH torques over 2 ms add a little negative damping (K_p Δt / 2 = 0.5 N·s/m against
    // K_d = 50): far too little to make the energy grow.
    ASSERT_LE(energy, previous + 1e-9 * start) << "at " << result.time_s[k] << " s";
    previous = energy;
  }
  EXPECT_GT(start, 0.1);  // the spring was well stretched (½ · 500 · (~4 cm)²)
  EXPECT_LT(previous, 1e-6 * start);
  EXPECT_LT((result.truth.back().tool_position_m[1] - held.position_m).norm(), 1e-4);
}

struct SettleCase {
  GraspMode mode;
  double stiffness_N_per_m;
  double object_mass_kg;
};

std::string case_name(const ::testing::TestParamInfo<SettleCase>& info) {
  return std::string(to_string(info.param.mode)) + "_Kp" +
         std::to_string(static_cast<int>(info.param.stiffness_N_per_m)) + "_mass" +
         std::to_string(static_cast<int>(info.param.object_mass_kg * 1000)) + "g";
}

class TwoArmPlantStep : public ::testing::TestWithParam<SettleCase> {};

// Settling time to 1 mm of the final position after a 5 cm set-point step (a 0.1 s quintic),
// stated bound 1.5 s (measured 0.35–0.83 s). The damping acts on ȧ − ȧ_d, so during the ramp
// the arm follows the set point and the step leaves only a few millimetres to the slow pole
// (K_d = 50 N·s/m throughout: at K_p = 100 N/m the motion is overdamped, slow pole about 2.3 /s).
TEST_P(TwoArmPlantStep, FiveCentimetreStepSettlesToOneMillimetre) {
  const SettleCase c = GetParam();
  const TwoArmPlant plant(ideal_config(c.stiffness_N_per_m));
  // 2 s to settle the object's sag first; the step over 0.1 s; then 6 s.
  const Eigen::Vector3d step_m(0.0, 0.03, 0.04);
  const Task task = moving_task(c.mode, step_m, 2.0, 2.1, 8.1, c.mode == GraspMode::both);
  const Recording result = run(plant, task, c.object_mass_kg, 0.01);
  const Eigen::Vector3d final_m = result.truth.back().tool_position_m[1];
  double settled_s = 0.0;
  for (size_t k = 0; k < result.time_s.size(); ++k)
    if ((result.truth[k].tool_position_m[1] - final_m).norm() > 1e-3) settled_s = result.time_s[k];
  EXPECT_LT(settled_s - 2.1, 1.5);
  // It moved by the step (the sag is the same before and after).
  const size_t before = static_cast<size_t>(2.0 / 0.01);
  EXPECT_NEAR((final_m - result.truth[before].tool_position_m[1]).norm(), 0.05, 0.005);
  // And has come to rest there.
  EXPECT_LT(result.truth.back().joint_rates_rad_per_s[1].norm(), 1e-3);
  RecordProperty("settling_time_s", std::to_string(settled_s - 2.1));
  std::printf("settling time %.3f s\n", settled_s - 2.1);
}

INSTANTIATE_TEST_SUITE_P(GainsMassesModes, TwoArmPlantStep,
                         ::testing::Values(SettleCase{GraspMode::empty, 100.0, 0.0},
                                           SettleCase{GraspMode::empty, 2000.0, 0.0},
                                           SettleCase{GraspMode::WAM2, 500.0, 2.05},
                                           SettleCase{GraspMode::WAM2, 2000.0, 0.0},
                                           SettleCase{GraspMode::both, 100.0, 0.0},
                                           SettleCase{GraspMode::both, 500.0, 2.05},
                                           SettleCase{GraspMode::both, 2000.0, 2.05}),
                         case_name);

// Over the samples before `until_s`, of |τ| / limit.
double largest_torque_fraction(const TwoArmPlantConfig& config, const Recording& result,
                               double until_s = std::numeric_limits<double>::infinity()) {
  double largest = 0.0;
  for (size_t k = 0; k < result.truth.size() && result.time_s[k] < until_s; ++k)
    for (int arm = 0; arm < 2; ++arm) {
      const JointVector limits = (arm == 0 ? config.wam1 : config.wam2).torque_limits_N_m();
      largest = std::max(
          largest, result.truth[k].torques_N_m[arm].cwiseAbs().cwiseQuotient(limits).maxCoeff());
    }
  return largest;
}

// Springs in series: K_P1, two grasps, K_P2: 1 / (2/500 + 2/5000) = 227 N/m, so 3 cm apart the
// arms pull with 6.8 N; bound 8 N over the whole run, the grasp transients included.
TEST(TwoArmPlant, InternalForceInModeBothIsTheSeriesSpringForce) {
  const TwoArmPlant plant(ideal_config());
  const Task task = moving_task(GraspMode::both, {0.03, 0.0, 0.0}, 1.0, 3.0, 8.0, false);
  const Recording result = run(plant, task, 2.05, 0.01);
  double largest_N = 0.0;
  for (const TwoArmSnapshot& s : result.truth) largest_N = std::max(largest_N, s.internal_force_N);
  const double series_N_per_m = 1.0 / (2.0 / 500.0 + 2.0 / 5000.0);
  EXPECT_LT(largest_N, 8.0);
  EXPECT_NEAR(result.truth.back().internal_force_N, series_N_per_m * 0.03,
              0.1 * series_N_per_m * 0.03);
  EXPECT_LT(largest_torque_fraction(plant.config(), result), 0.999);  // never saturated
}

class ShippedArmTask : public ::testing::TestWithParam<std::string> {
 protected:
  const TaskConfig tasks = TaskConfig::load(kConfigDir + "/task_arm.yaml");
};

// Whether a sample saturates WAM1's J2 (index 1), the only joint the tug in "stuck" saturates.
bool wam1_shoulder_saturated(const TwoArmPlantConfig& config, const TwoArmSnapshot& s) {
  return std::abs(s.torques_N_m[0](1)) >= 0.999 * config.wam1.joints[1].torque_limit_N_m;
}

// The whole 60 s task with the heaviest object and every plant effect on: within joint limits,
// no torque saturated (but see "stuck"), both tools within 7 cm of their set points (4 cm sag at
// 500 N/m, plus up to 6.5 cm while WAM2 drags WAM1 in "stuck").
TEST_P(ShippedArmTask, FullRunStaysInsideLimitsAndTracks) {
  const TwoArmPlant plant(shipped_config());
  const Task task = tasks.task(GetParam());
  const Recording result = run(plant, task, 2.05, 0.1);
  const TwoArmPlantConfig& config = plant.config();
  double worst_tracking_m = 0.0;
  for (size_t k = 0; k < result.time_s.size(); ++k) {
    const TwoArmSnapshot& s = result.truth[k];
    for (int arm = 0; arm < 2; ++arm) {
      const Wam4Parameters& p = arm == 0 ? config.wam1 : config.wam2;
      ASSERT_TRUE((s.joint_angles_rad[arm].array() > p.lower_limits_rad().array()).all() &&
                  (s.joint_angles_rad[arm].array() < p.upper_limits_rad().array()).all())
          << p.name << " at " << result.time_s[k] << " s";
      const SetPoint set_point =
          (arm == 0 ? task.plan.wam1 : task.plan.wam2).sample(result.time_s[k]);
      worst_tracking_m =
          std::max(worst_tracking_m, (s.tool_position_m[arm] - set_point.position_m).norm());
    }
  }
  EXPECT_LT(worst_tracking_m, 0.07);
  // In "stuck" WAM1 keeps its grip and WAM2's 10 cm pull-away (38–46 s, docs/model.md, the task) is
  // a tug of war: K_P2 pulls through the grasp springs with up to 22 N along +x on WAM1's hand,
  // 0.33 m above WAM1's J2 axis, adding 7 N·m to the 13 N·m J2 already spends holding its arm
  // and half the object: more than its 20 N·m. J2 saturates from about 43 s and WAM1 is dragged
  // 6 cm off its set point; when WAM2 lets go (about 47 s), WAM1, still out there, takes the
  // whole weight while it springs back, and J2 stays saturated for another 0.6 s. Everywhere
  // else every joint stays below its limit.
  const bool stuck = GetParam() == "stuck";
  double released_s = 0.0;  // when WAM2 let go: the end of mode both
  for (size_t k = 0; k < result.truth.size(); ++k)
    if (result.truth[k].mode == GraspMode::both) released_s = result.time_s[k] + 0.1;
  std::vector<size_t> saturated;
  std::vector<TwoArmSnapshot> others;  // WAM1's J2 left out from the tug to 1 s after it
  for (size_t k = 0; k < result.truth.size(); ++k) {
    TwoArmSnapshot s = result.truth[k];
    if (wam1_shoulder_saturated(config, s)) saturated.push_back(k);
    if (stuck && result.time_s[k] >= 38.0 && result.time_s[k] < released_s + 1.0)
      s.torques_N_m[0](1) = 0.0;
    others.push_back(s);
  }
  const double largest = largest_torque_fraction(config, {result.time_s, others});
  EXPECT_LT(largest, 0.999);
  std::printf("worst tracking error %.1f mm, largest torque %.0f %% of its limit%s\n",
              worst_tracking_m * 1e3, 100 * largest, stuck ? " (but WAM1's J2 in the tug)" : "");
  if (!stuck) return;
  ASSERT_FALSE(saturated.empty());
  for (size_t k : saturated) {
    if (result.time_s[k] < released_s) {
      EXPECT_GT(result.truth[k].internal_force_N, 18.0) << result.time_s[k] << " s";
    }
  }
  // Up to the saturation, J2's torque grows by the pull's moment: ΔF_internal · tool height
  // (within 25 %: the dragged arm's own weight also leans further out).
  const TwoArmSnapshot& before = result.truth[380];  // 38 s, as the pull begins
  const TwoArmSnapshot& last = result.truth[saturated.front() - 1];
  const double moment_N_m =
      (last.internal_force_N - before.internal_force_N) * last.tool_position_m[0].z();
  EXPECT_NEAR(before.torques_N_m[0](1) - last.torques_N_m[0](1), moment_N_m, 0.25 * moment_N_m);
  std::printf("WAM1's J2 saturated from %.1f s to %.1f s; internal force %.1f N at the onset\n",
              result.time_s[saturated.front()], result.time_s[saturated.back()],
              last.internal_force_N);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedArmTask,
                         ::testing::Values("transfer", "missed", "stuck", "slipped"));

TEST(TwoArmPlant, TransferCarriesTheObjectToTheDropOff) {
  const TwoArmPlant plant(shipped_config());
  const Task task = TaskConfig::load(kConfigDir + "/task_arm.yaml").task("transfer");
  const Trace trace = simulate(plant, task, {1.175, 1, 0}, 0.1);
  const int object_z = trace.extra_column("object_z_m");
  ASSERT_GE(object_z, 0);
  EXPECT_NEAR(trace.extra(0, object_z), 0.20, 1e-12);   // on its support at the pick-up point
  EXPECT_NEAR(trace.extra(90, object_z), 0.20, 1e-12);  // 9 s: still there
  // 30 s: in WAM1's hand at the hand-over point, sagging by m g (1/K_p + 1/k_grasp).
  const double sag_m = 1.175 * 9.81 * (1.0 / 500.0 + 1.0 / 5000.0);
  EXPECT_NEAR(trace.extra(300, object_z), 0.35 - sag_m, 0.003);
  EXPECT_NEAR(trace.extra(600, object_z), 0.20, 0.03);  // released at WAM2's drop-off
}

TEST(TwoArmPlant, SameSeedGivesIdenticalTraces) {
  const TwoArmPlant plant(shipped_config());
  const Task task = TaskConfig::load(kConfigDir + "/task_arm.yaml").task("transfer");
  const Trace first = simulate(plant, task, {2.05, 7, 3}, 0.1);
  const Trace again = simulate(plant, task, {2.05, 7, 3}, 0.1);
  const Trace other = simulate(plant, task, {2.05, 7, 4}, 0.1);
  ASSERT_EQ(first.samples.size(), again.samples.size());
  EXPECT_EQ(first.extra_values, again.extra_values);
  for (size_t k = 0; k < first.samples.size(); ++k) {
    ASSERT_EQ(first.samples[k].position_m, again.samples[k].position_m) << k;
    ASSERT_EQ(first.samples[k].velocity_m_per_s, again.samples[k].velocity_m_per_s) << k;
    ASSERT_EQ(first.samples[k].mode, again.samples[k].mode) << k;
  }
  EXPECT_NE(first.samples.back().position_m, other.samples.back().position_m);
}

double largest_tool_difference_m(const Recording& a, const Recording& b) {
  double largest = 0.0;
  for (size_t k = 0; k < a.truth.size(); ++k)
    for (int arm = 0; arm < 2; ++arm)
      largest = std::max(
          largest, (a.truth[k].tool_position_m[arm] - b.truth[k].tool_position_m[arm]).norm());
  return largest;
}

Task first_seconds_of_transfer() {
  Task task = TaskConfig::load(kConfigDir + "/task_arm.yaml").task("transfer");
  task.plan.duration_s = 12.0;  // the pick-up, with its grasp change
  return task;
}

// Carrying CVODE's history across control ticks (the shipped choice) gives the trajectory of
// restarting at every tick to within the integration tolerance (compared at 1e-5: at the
// shipped 1e-3 the restarts' order-1 steps are the less accurate of the two, 3 mm off).
TEST(TwoArmPlant, StoppingAtTicksMatchesRestartingAtTicks) {
  TwoArmPlantConfig config = shipped_config();
  config.integrator.relative_tolerance = 1e-5;
  config.integrator.absolute_tolerance = 1e-7;
  const Task task = first_seconds_of_transfer();
  const TwoArmPlant carrying_on(config);
  config.reset_at_control_ticks = true;
  const TwoArmPlant restarting(config);
  const Recording a = run(carrying_on, task, 2.05, 0.1);
  const Recording b = run(restarting, task, 2.05, 0.1);
  EXPECT_LT(largest_tool_difference_m(a, b), 1e-4);
  EXPECT_LT(a.truth.back().integrator.reinitialisations * 100,
            b.truth.back().integrator.reinitialisations);
}

// The shipped tolerances are loose (1e-3 relative), because every tick costs steps; they keep
// the tools within half a millimetre of a run at 1e-6 (half the encoder noise's σ).
TEST(TwoArmPlant, ShippedTolerancesTrackATightRun) {
  TwoArmPlantConfig config = shipped_config();
  const Task task = first_seconds_of_transfer();
  const TwoArmPlant shipped(config);
  config.integrator.relative_tolerance = 1e-6;
  config.integrator.absolute_tolerance = 1e-8;
  const TwoArmPlant tight(config);
  const Recording a = run(shipped, task, 2.05, 0.1);
  const Recording b = run(tight, task, 2.05, 0.1);
  EXPECT_LT(largest_tool_difference_m(a, b), 5e-4);
  // About one step per tick: each of the 6000 ticks is a stop.
  EXPECT_LT(a.truth.back().integrator.steps, 2 * 6000);
}

}  // namespace
}  // namespace handover
