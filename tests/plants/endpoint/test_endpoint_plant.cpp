#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/text_file.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

EndpointPlantConfig ideal_config() {
  EndpointPlantConfig config = EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml");
  config.effects.gravity_compensation_bias_sigma_N = 0.0;
  config.effects.coulomb_friction_N = 0.0;
  config.effects.encoder_offset_sigma_m = 0.0;
  config.noise = {0.0, 0.0};
  config.integrator.relative_tolerance = 1e-12;
  config.integrator.absolute_tolerance = 1e-14;
  return config;
}

// A task holding both set points still, with one command at t = 0 whose window is so short that
// the mode switch happens at t = 0 to within 1e-9 s, while the arm is at rest.
Task step_task(GraspMode from, HandCommand command, GraspMode to) {
  Task task;
  task.plan.wam1 = Trajectory({{0.0, {0.50, 0.00, 0.40}, 0.0}});
  task.plan.wam2 = Trajectory({{0.0, {0.53, -0.02, 0.41}, 0.0}});
  task.scenario.initial_mode = from;
  task.plan.commands = {{command, 0.0, 1e-9}};
  task.scenario.outcomes.set(command, from, to);
  task.plan.duration_s = 10.0;
  return task;
}

// Closed-form solution of m ẍ + d ẋ + k x = k x_eq, x(0) = x0, ẋ(0) = 0 (underdamped).
double underdamped(double m, double d, double k, double x_eq, double x0, double t) {
  const double omega = std::sqrt(k / m), zeta = d / (2.0 * std::sqrt(k * m));
  const double omega_d = omega * std::sqrt(1.0 - zeta * zeta);
  const double a = x0 - x_eq, b = zeta * omega * a / omega_d;
  return x_eq +
         std::exp(-zeta * omega * t) * (a * std::cos(omega_d * t) + b * std::sin(omega_d * t));
}

// Where eqs. 4–6 come to rest (docs/model.md, x_d1 in eq. 6), written out per mode from the
// config's numbers, independent of EndpointPlant::equilibrium:
//   empty: K2 (x_d2 − x) = 0;  WAM2: K2 (x_d2 − x) − m_obj g e_z = 0;
//   both:  K2 (x_d2 − x) + K1 (x_d1 − x) − m_obj g e_z = 0.
Eigen::Vector3d rest_point(GraspMode mode, const ImpedanceParameters& p, const Eigen::Vector3d& xd1,
                           const Eigen::Vector3d& xd2, double object_mass_kg) {
  Eigen::Vector3d x;
  for (int i = 0; i < 3; ++i) {
    const double k2 = p.wam2_stiffness_N_per_m[i], k1 = p.wam1_stiffness_N_per_m[i];
    const double weight = (i == 2 && mode != GraspMode::empty) ? object_mass_kg * 9.81 : 0.0;
    x[i] = mode == GraspMode::both ? (k2 * xd2[i] + k1 * xd1[i] - weight) / (k1 + k2)
                                   : xd2[i] - weight / k2;
  }
  return x;
}

struct ModeCase {
  GraspMode from;
  HandCommand command;
  GraspMode to;
};

class EndpointClosedForm : public ::testing::TestWithParam<ModeCase> {};

TEST_P(EndpointClosedForm, CvodeMatchesTheLinearOdeSolution) {
  const ModeCase c = GetParam();
  const EndpointPlant plant(ideal_config());
  const Task task = step_task(c.from, c.command, c.to);
  const double object_mass = 2.05;
  const Trace trace = simulate(plant, task, {object_mass, 1, 0}, 0.1);
  const ImpedanceParameters& p = plant.config().impedance;
  const Eigen::Vector3d xd1 = task.plan.wam1.sample(0).position_m,
                        xd2 = task.plan.wam2.sample(0).position_m;
  ASSERT_EQ(p.gravity_m_per_s2, 9.81);
  const Eigen::Vector3d start = rest_point(c.from, p, xd1, xd2, object_mass);
  const Eigen::Vector3d end = rest_point(c.to, p, xd1, xd2, object_mass);
  const double scale = (end - start).norm();
  ASSERT_GT(scale, 1e-3);
  double mass = p.wam2_mass_kg + (c.to != GraspMode::empty ? object_mass : 0.0) +
                (c.to == GraspMode::both ? p.wam1_mass_kg : 0.0);
  double worst = 0.0;
  for (const TraceSample& s : trace.samples)
    for (int i = 0; i < 3; ++i) {
      double k = p.wam2_stiffness_N_per_m[i], d = p.wam2_damping_N_s_per_m[i];
      if (c.to == GraspMode::both) {
        k += p.wam1_stiffness_N_per_m[i];
        d += p.wam1_damping_N_s_per_m[i];
      }
      worst = std::max(
          worst, std::abs(s.position_m[i] - underdamped(mass, d, k, end[i], start[i], s.time_s)));
    }
  EXPECT_LE(worst / scale, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(
    EachMode, EndpointClosedForm,
    ::testing::Values(ModeCase{GraspMode::both, HandCommand::WAM2_OPEN, GraspMode::empty},
                      ModeCase{GraspMode::empty, HandCommand::WAM2_CLOSE, GraspMode::WAM2},
                      ModeCase{GraspMode::WAM2, HandCommand::WAM1_CLOSE, GraspMode::both}));

TEST(EndpointPlant, SagInModeWam2IsWeightOverStiffness) {
  const EndpointPlant plant(ideal_config());
  Task task = step_task(GraspMode::empty, HandCommand::WAM2_CLOSE, GraspMode::WAM2);
  task.plan.duration_s = 20.0;
  const Trace trace = simulate(plant, task, {1.175, 1, 0}, 0.1);
  const TraceSample& last = trace.samples.back();
  const double sag = 1.175 * 9.81 / 500.0;
  EXPECT_NEAR(last.setpoint2_m.z() - last.position_m.z(), sag, 1e-6);
  EXPECT_NEAR(last.position_m.x(), last.setpoint2_m.x(), 1e-6);
}

TEST(EndpointPlant, StateIsContinuousAcrossASwitch) {
  EndpointPlantConfig config = ideal_config();
  const EndpointPlant plant(config);
  Task task = step_task(GraspMode::empty, HandCommand::WAM2_CLOSE, GraspMode::both);
  task.plan.commands = {{HandCommand::WAM2_CLOSE, 1.0, 0.02}};
  task.plan.wam2 = Trajectory({{0.0, {0.53, 0, 0.41}, 0}, {2.0, {0.63, 0, 0.41}, 0}});
  const Trace trace = simulate(plant, task, {2.05, 3, 0}, 0.001);
  // Across the switch, position moves by at most |v| Δt and velocity by at most |a| Δt.
  for (size_t k = 1; k < trace.samples.size(); ++k) {
    const TraceSample &a = trace.samples[k - 1], &b = trace.samples[k];
    EXPECT_LE((b.position_m - a.position_m).norm(), 0.001 * 1.0) << b.time_s;
    EXPECT_LE((b.velocity_m_per_s - a.velocity_m_per_s).norm(), 0.001 * 20.0) << b.time_s;
  }
  EXPECT_EQ(trace.samples.front().mode, GraspMode::empty);
  EXPECT_EQ(trace.samples.back().mode, GraspMode::both);
}

class ShippedTask : public ::testing::Test {
 protected:
  TaskConfig task_config = TaskConfig::load(kConfigDir + "/task.yaml");
  EndpointPlant plant{EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml")};
};

std::vector<GraspMode> collapsed_modes(const Trace& trace) {
  std::vector<GraspMode> modes;
  for (const TraceSample& s : trace.samples)
    if (modes.empty() || modes.back() != *s.mode) modes.push_back(*s.mode);
  return modes;
}

TEST_F(ShippedTask, EachScenarioHasItsTrueModeSequence) {
  using enum GraspMode;
  const std::map<std::string, std::vector<GraspMode>> expected = {
      {"transfer", {empty, both, WAM2, empty}},
      {"missed", {empty}},
      {"stuck", {empty, both, empty}},
      {"slipped", {empty, both, empty}}};
  for (const auto& [scenario, modes] : expected) {
    const Task task = task_config.task(scenario);
    for (uint64_t trial = 0; trial < 5; ++trial) {
      const Trace trace = simulate(plant, task, {1.175, 42, trial}, 0.1);
      EXPECT_EQ(collapsed_modes(trace), modes) << scenario << " trial " << trial;
      // Every change of the true mode falls inside a command window (or on the sample after it,
      // when the outcome lands between the window's last sample and its end).
      for (size_t k = 1; k < trace.samples.size(); ++k) {
        if (trace.samples[k].mode != trace.samples[k - 1].mode) {
          EXPECT_TRUE(trace.samples[k - 1].command.has_value() || trace.samples[k].command)
              << scenario << " at " << trace.samples[k].time_s;
        }
      }
    }
  }
}

TEST_F(ShippedTask, OutcomeInstantsSpreadOverTheWindow) {
  const Task task = task_config.task("transfer");
  double earliest = 1e9, latest = -1e9;
  for (uint64_t trial = 0; trial < 40; ++trial) {
    const Trace trace = simulate(plant, task, {2.05, 5, trial}, 0.1);
    for (const TraceSample& s : trace.samples)
      if (s.mode == GraspMode::both) {
        earliest = std::min(earliest, s.time_s);
        latest = std::max(latest, s.time_s);
        break;
      }
  }
  // WAM2-CLOSE's window is [33.5, 34.5): first samples in both span most of it.
  EXPECT_GE(earliest, 33.5);
  EXPECT_LE(earliest, 33.8);
  EXPECT_GE(latest, 34.2);
  EXPECT_LE(latest, 34.5 + 1e-9);
}

TEST_F(ShippedTask, SameSeedGivesByteIdenticalTraceRegardlessOfOtherTrials) {
  testing::TempDir dir;
  const Task task = task_config.task("slipped");
  write_trace(simulate(plant, task, {0.55, 7, 3}, 0.1), dir.file("alone.csv"));
  for (uint64_t trial = 0; trial < 6; ++trial)
    write_trace(simulate(plant, task, {0.55, 7, trial}, 0.1),
                dir.file("batch" + std::to_string(trial) + ".csv"));
  EXPECT_EQ(read_text_file(dir.file("alone.csv")), read_text_file(dir.file("batch3.csv")));
  EXPECT_NE(read_text_file(dir.file("batch2.csv")), read_text_file(dir.file("batch3.csv")));
}

// docs/model.md: the per-trial bias force (σ 2 N per axis, 4 mm at 500 N/m), friction (1 N) and
// encoder offset (σ 3 mm per axis) give steady-state errors of a few millimetres to a few
// centimetres. At rest in `empty` (5–15 s, WAM2 held still) the error is those effects alone:
// about 5–15 mm, not the 1–2 mm of encoder noise alone, nor more than a few cm. Holding the
// 2.05 kg object in `WAM2` (37.5–38 s) WAM2 sags m g / K_P2 = 4.0 cm on top of them.
TEST_F(ShippedTask, SteadyStateErrorsAreAFewMillimetresToCentimetres) {
  const Task task = task_config.task("transfer");
  const double sag_m = 2.05 * 9.81 / plant.config().impedance.wam2_stiffness_N_per_m.z();
  double empty_sum = 0.0, sag_sum = 0.0;
  const int trials = 20;
  for (int trial = 0; trial < trials; ++trial) {
    const Trace trace = simulate(plant, task, {2.05, 9, static_cast<uint64_t>(trial)}, 0.1);
    double empty_error = 0.0, sag = 0.0;
    int empty_samples = 0, sag_samples = 0;
    for (const TraceSample& s : trace.samples) {
      const Eigen::Vector3d error = s.position_m - s.setpoint2_m;
      if (s.time_s >= 5.0 && s.time_s <= 15.0) empty_error += error.norm(), ++empty_samples;
      if (s.time_s >= 37.5 && s.time_s <= 38.0 && s.mode == GraspMode::WAM2)
        sag += -error.z(), ++sag_samples;
      EXPECT_LT(error.norm(), 0.08) << "trial " << trial << " at " << s.time_s;
    }
    ASSERT_GT(empty_samples, 90);
    ASSERT_GT(sag_samples, 3) << "trial " << trial;
    empty_error /= empty_samples;
    sag /= sag_samples;
    EXPECT_GT(empty_error, 0.001) << "trial " << trial;
    EXPECT_LT(empty_error, 0.03) << "trial " << trial;
    EXPECT_NEAR(sag, sag_m, 0.015) << "trial " << trial;
    empty_sum += empty_error;
    sag_sum += sag;
  }
  EXPECT_GT(empty_sum / trials, 0.004);
  EXPECT_LT(empty_sum / trials, 0.015);
  EXPECT_NEAR(sag_sum / trials, sag_m, 0.003);
}

}  // namespace
}  // namespace handover

namespace handover {
namespace {

// The recorded true state is the simulated one, not the measurement (issue 26 #2): with the
// shipped encoder noise and offsets on, measurement minus truth has, per axis, the configured
// noise's spread (601 samples: the sample standard deviation within 20 % of sigma is about seven
// standard errors) about a constant offset; a plant that recorded its measurement as the truth
// would show no spread, one that recorded the set point a spread of centimetres.
TEST(EndpointPlantTruth, MeasurementMinusTruthIsTheEncoderNoiseAboutAConstantOffset) {
  const EndpointPlantConfig config = EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml");
  const EndpointPlant plant(config);
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  const Trace trace = simulate(plant, task, {2.05, 11, 4}, 0.1);
  const double n = static_cast<double>(trace.samples.size());
  ASSERT_GT(n, 500.0);
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name(1, "xyz"[axis]);
    const int position = trace.extra_column("true_" + name),
              velocity = trace.extra_column("true_v" + name);
    ASSERT_GE(position, 0);
    ASSERT_GE(velocity, 0);
    double sum_p = 0, sum_pp = 0, sum_v = 0, sum_vv = 0;
    for (size_t k = 0; k < trace.samples.size(); ++k) {
      const double dp = trace.samples[k].position_m[axis] - trace.extra(k, position);
      const double dv = trace.samples[k].velocity_m_per_s[axis] - trace.extra(k, velocity);
      sum_p += dp, sum_pp += dp * dp, sum_v += dv, sum_vv += dv * dv;
    }
    const double mean_p = sum_p / n, mean_v = sum_v / n;
    const double sd_p = std::sqrt((sum_pp - n * mean_p * mean_p) / (n - 1));
    const double sd_v = std::sqrt((sum_vv - n * mean_v * mean_v) / (n - 1));
    SCOPED_TRACE(name);
    EXPECT_NEAR(sd_p, config.noise.position_sigma_m, 0.2 * config.noise.position_sigma_m);
    EXPECT_NEAR(sd_v, config.noise.velocity_sigma_m_per_s,
                0.2 * config.noise.velocity_sigma_m_per_s);
    // Velocities have no offset: their mean error is the noise's, within 5 standard errors.
    EXPECT_LT(std::abs(mean_v), 5.0 * config.noise.velocity_sigma_m_per_s / std::sqrt(n));
  }
}

}  // namespace
}  // namespace handover
