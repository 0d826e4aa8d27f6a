#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "properties/estimate_signals.hpp"
#include "properties/property_suite.hpp"
#include "simulation/online_trial.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

// Three samples; WAM2 is 3-4-0 (5 m) from its set point at t = 0.5 and on it otherwise.
Trace small_trace() {
  Trace trace;
  for (int i = 0; i < 3; ++i) {
    TraceSample sample;
    sample.time_s = 0.5 * i;
    sample.position_m = Vec3(1.0, 2.0, 3.0);
    sample.setpoint2_m = i == 1 ? Vec3(4.0, 6.0, 3.0) : sample.position_m;
    sample.mode = GraspMode::empty;
    trace.samples.push_back(sample);
  }
  return trace;
}

const char kHeader[] = "time,map_mode,p_empty,p_WAM2,p_both,x,y,z,captured_mass\n";

std::string error_for(const std::string& estimates_path) {
  SignalTable table = make_run_signal_table(small_trace());
  try {
    add_estimate_signals(estimates_path, &table);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A 60 s run at 0.1 s whose estimate errors are drawn from N(0, P) times `scale` for a fixed
// 2×2 block P per axis: NEES is scale² times a χ² with 6 degrees of freedom.
Trace estimated_trace(double scale, bool with_truth) {
  const double a = 4e-4, b = 1e-4, c = 1e-3;  // P = [a b; b c], positive definite
  RandomStream noise(3, 0, RandomPurpose::sensor_noise);
  Trace trace;
  std::vector<std::vector<double>> columns(3 * 7 + 1);
  for (int i = 0; i <= 600; ++i) {
    TraceSample sample;
    sample.time_s = 0.1 * i;
    sample.mode = GraspMode::empty;
    trace.samples.push_back(sample);
    columns[0].push_back(0.0);  // map_mode_index
    for (int axis = 0; axis < 3; ++axis) {
      // e = L z with L the Cholesky factor of P.
      const double z1 = noise.normal(0.0, 1.0), z2 = noise.normal(0.0, 1.0);
      const double e_position = std::sqrt(a) * z1,
                   e_velocity = b / std::sqrt(a) * z1 + std::sqrt(c - b * b / a) * z2;
      const double truth = std::sin(0.1 * i + axis), true_velocity = std::cos(0.1 * i + axis);
      const double values[7] = {truth + scale * e_position,
                                true_velocity + scale * e_velocity,
                                truth,
                                true_velocity,
                                a,
                                b,
                                c};
      for (int k = 0; k < 7; ++k) columns[1 + 7 * axis + k].push_back(values[k]);
    }
  }
  trace.add_extra_column("map_mode_index", columns[0]);
  const std::string axes[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const std::string& s = axes[axis];
    const std::string names[7] = {
        "est_" + s,           "est_v" + s,           "true_" + s,           "true_v" + s,
        "cov_" + s + "_" + s, "cov_" + s + "_v" + s, "cov_v" + s + "_v" + s};
    for (int k = 0; k < 7; ++k)
      if (with_truth || k < 2 || k > 3) trace.add_extra_column(names[k], columns[1 + 7 * axis + k]);
  }
  return trace;
}

Verdict verdict_of(const std::string& suite_file, const std::string& property, const Trace& trace) {
  const PropertySuite suite =
      PropertySuite::load_file(std::string(HANDOVER_CONFIG_DIR) + "/suites/" + suite_file);
  for (const PropertyResult& r : check_suite(suite, make_run_signal_table(trace)).results)
    if (r.name == property) return r.verdict;
  ADD_FAILURE() << "no " << property << " in " << suite_file;
  return Verdict::not_applicable;
}

Verdict nees_verdict(const Trace& trace) {
  return verdict_of("consistency.yaml", "nees_consistent", trace);
}

TEST(EstimateSignals, NeesIsChiSquareForErrorsDrawnFromTheCovariance) {
  const SignalTable table = make_run_signal_table(estimated_trace(1.0, true));
  const std::vector<double>& nees = table.numeric("nees");
  double mean = 0.0;
  for (double value : nees) mean += value / static_cast<double>(nees.size());
  EXPECT_NEAR(mean, 6.0, 3.0 * std::sqrt(12.0 / 601.0));  // χ²(6): mean 6, variance 12
  // The trailing 5 s mean at 60 s is the mean of the last 50 samples.
  double last = 0.0;
  for (size_t i = nees.size() - 50; i < nees.size(); ++i) last += nees[i] / 50.0;
  EXPECT_NEAR(table.numeric("nees_average").back(), last, 1e-12);
  EXPECT_EQ(nees_verdict(estimated_trace(1.0, true)), Verdict::holds);
  EXPECT_EQ(nees_verdict(estimated_trace(2.0, true)), Verdict::fails);  // overconfident
  EXPECT_EQ(nees_verdict(estimated_trace(0.5, true)), Verdict::fails);  // too cautious
  // Without the true state (a recording from the hardware) the property is not applicable.
  EXPECT_EQ(nees_verdict(estimated_trace(1.0, false)), Verdict::not_applicable);
  // The estimator suite asks only that the estimate is not overconfident.
  auto not_overconfident = [](double scale) {
    return verdict_of("estimator.yaml", "nees_not_overconfident", estimated_trace(scale, true));
  };
  EXPECT_EQ(not_overconfident(1.0), Verdict::holds);
  EXPECT_EQ(not_overconfident(0.5), Verdict::holds);
  EXPECT_EQ(not_overconfident(2.0), Verdict::fails);
}

TEST(EstimateSignals, TrackingErrorIsTheDistanceToTheSetPoint) {
  const SignalTable table = make_run_signal_table(small_trace());
  EXPECT_EQ(table.numeric("tracking_error"), (std::vector<double>{0.0, 5.0, 0.0}));
  EXPECT_GE(table.mode_index("mode"), 0);  // the trace's own signals are still there
}

TEST(EstimateSignals, AddsTheEstimateColumns) {
  testing::TempDir directory;
  const std::string path = directory.write("est.csv", std::string(kHeader) +
                                                          "0,empty,1,0,0,1,2,3,1\n"
                                                          "0.5,WAM2,0.1,0.8,0.1,1,2,5,0.995\n"
                                                          "1,both,0,0,1,1,2,3,1\n");
  SignalTable table = make_run_signal_table(small_trace());
  add_estimate_signals(path, &table);
  const ModeColumn& map_mode = table.mode("map_mode");
  EXPECT_EQ(map_mode.category_names(), "empty, WAM2, both");
  EXPECT_EQ(map_mode.indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(table.numeric("p_WAM2")[1], 0.8);
  EXPECT_EQ(table.numeric("est_z")[1], 5.0);
  EXPECT_EQ(table.numeric("captured_mass")[1], 0.995);
  EXPECT_EQ(table.numeric("estimate_error"), (std::vector<double>{0.0, 2.0, 0.0}));
  EXPECT_EQ(table.numeric_index("x"), -1);  // states only under their prefix
}

TEST(EstimateSignals, RejectsTimesThatDifferFromTheTrace) {
  testing::TempDir directory;
  const std::string path =
      directory.write("est.csv", std::string(kHeader) +
                                     "0,empty,1,0,0,1,2,3,1\n0.6,empty,1,0,0,1,2,3,1\n"
                                     "1,empty,1,0,0,1,2,3,1\n");
  EXPECT_EQ(error_for(path), path +
                                 ":3: field 'time': time 0.6 differs from the trace's 0.5 at "
                                 "sample 1; estimates must come from this trace");
}

TEST(EstimateSignals, RejectsAnotherLength) {
  testing::TempDir directory;
  const std::string path =
      directory.write("est.csv", std::string(kHeader) + "0,empty,1,0,0,1,2,3,1\n");
  EXPECT_EQ(error_for(path), path +
                                 ":2: has 1 samples but the trace has 3; estimates must come "
                                 "from this trace");
}

TEST(EstimateSignals, RejectsUnknownModesMissingColumnsAndNonFiniteNumbers) {
  testing::TempDir directory;
  const std::string unknown_mode =
      directory.write("mode.csv", std::string(kHeader) +
                                      "0,empty,1,0,0,1,2,3,1\n0.5,WAM1,1,0,0,1,2,3,1\n"
                                      "1,empty,1,0,0,1,2,3,1\n");
  EXPECT_EQ(error_for(unknown_mode),
            unknown_mode +
                ":3: field 'map_mode': unknown mode 'WAM1'; expected one of empty, "
                "WAM2, both");
  const std::string no_map = directory.write("no_map.csv", "time,p_empty\n0,1\n0.5,1\n1,1\n");
  EXPECT_EQ(error_for(no_map), no_map + ":1: field 'map_mode': missing column");
  const std::string not_finite =
      directory.write("nan.csv", std::string(kHeader) +
                                     "0,empty,1,0,0,1,2,3,1\n0.5,empty,1,0,0,1,nan,3,1\n"
                                     "1,empty,1,0,0,1,2,3,1\n");
  EXPECT_NE(error_for(not_finite).find(not_finite + ":3:"), std::string::npos)
      << error_for(not_finite);
}

TEST(EstimateSignals, KnowsWhichNamesOnlyEstimatesProvide) {
  EXPECT_TRUE(is_estimate_signal("map_mode"));
  EXPECT_TRUE(is_estimate_signal("p_both"));
  EXPECT_TRUE(is_estimate_signal("est_x"));
  EXPECT_TRUE(is_estimate_signal("estimate_error"));
  EXPECT_TRUE(is_estimate_signal("captured_mass"));
  EXPECT_FALSE(is_estimate_signal("mode"));
  EXPECT_FALSE(is_estimate_signal("tracking_error"));
  EXPECT_FALSE(is_estimate_signal("pos_x"));
}

// The recorded truth is the plant's state without encoder offset or noise, and the recorded
// covariance is the estimator's: NEES from them grows ninefold when the encoders are three times
// noisier than the model believes.
TEST(NeesSignal, GrowsNinefoldWhenTheEncodersAreThreeTimesNoisierThanTheModelBelieves) {
  const std::string config_dir = HANDOVER_CONFIG_DIR;
  const TaskConfig tasks = TaskConfig::load(config_dir + "/task.yaml");
  const EndpointPlant plant(EndpointPlantConfig::load(config_dir + "/plant_endpoint.yaml"));
  EndpointPlantConfig quiet = plant.config();
  quiet.effects.encoder_offset_sigma_m = 0.0;
  quiet.noise = {0.0, 0.0};
  const DiscreteModel model = discretise(PhaModel::load(config_dir + "/pha_model.yaml", 2.05));
  auto run_on = [&](const EndpointPlantConfig& config) {
    return run_online_trial(EndpointPlant(config), 0.1, tasks.task("transfer"), model,
                            {2.05, 17, 0}, {});
  };
  const OnlineTrial exact = run_on(quiet);
  const int true_z = exact.trace.extra_column("true_z"),
            true_vx = exact.trace.extra_column("true_vx");
  ASSERT_GE(true_z, 0);
  for (size_t row = 0; row < exact.trace.samples.size(); row += 50) {
    EXPECT_EQ(exact.trace.extra(row, true_z), exact.trace.samples[row].position_m.z());
    EXPECT_EQ(exact.trace.extra(row, true_vx), exact.trace.samples[row].velocity_m_per_s.x());
  }
  EndpointPlantConfig model_noise = plant.config(), noisy = plant.config();
  model_noise.noise = {0.006, 0.02};  // configs/pha_model.yaml's observation noise
  noisy.noise = {0.018, 0.06};
  auto mean_nees = [&](const EndpointPlantConfig& config) {
    const auto table = make_run_signal_table(run_on(config).trace);
    const std::vector<double>& nees = table.numeric("nees");
    double mean = 0.0;
    for (double value : nees) mean += value / static_cast<double>(nees.size());
    return mean;
  };
  const double believed = mean_nees(model_noise), three_times = mean_nees(noisy);
  EXPECT_GT(three_times, 5.0 * believed);
  EXPECT_LT(three_times, 12.0 * believed);
}

}  // namespace
}  // namespace handover
