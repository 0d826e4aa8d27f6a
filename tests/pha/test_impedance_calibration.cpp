#include <gtest/gtest.h>

#include "core/task.hpp"
#include "pha/impedance_calibration.hpp"
#include "pha/model.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// The endpoint plant with known, non-default WAM2 parameters and only encoder noise.
EndpointPlantConfig known_plant() {
  EndpointPlantConfig config = EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml");
  config.effects.gravity_compensation_bias_sigma_N = 0.0;
  config.effects.coulomb_friction_N = 0.0;
  config.effects.encoder_offset_sigma_m = 0.0;
  config.impedance.wam2_mass_kg = 3.6;
  config.impedance.wam2_stiffness_N_per_m = {450.0, 560.0, 620.0};
  config.impedance.wam2_damping_N_s_per_m = {42.0, 55.0, 65.0};
  return config;
}

// The hand-over task moves WAM2 slowly, which excites K_P2 and K_D2 in x and y too little to
// identify them; calibration wants set-point steps: 5 cm moves over 0.3 s on each axis in turn,
// every 2 s, first empty-handed and, when `grasp`, after WAM2-CLOSE at 19.45 s with the object.
Task excitation_task(bool grasp) {
  std::vector<Waypoint> waypoints{{0.0, {0.65, 0.0, 0.4}, 0.0}};
  for (int move = 0; move < 19; ++move) {
    Eigen::Vector3d next = waypoints.back().position_m;
    next[move % 3] += (move / 3) % 2 == 0 ? 0.05 : -0.05;
    const double start_s =
        2.0 * (move + 1) - 0.25 + (move >= 9 ? 2.0 : 0.0);  // knots off the 0.1 s grid
    waypoints.push_back({start_s, waypoints.back().position_m, 0.0});
    waypoints.push_back({start_s + 0.3, next, 0.0});
  }
  Task task;
  task.plan.wam1 = Trajectory({{0.0, {0.35, 0.0, 0.4}, 0.0}});
  task.plan.wam2 = Trajectory(waypoints);
  task.plan.duration_s = 42.0;
  if (grasp) {
    task.plan.commands = {{HandCommand::WAM2_CLOSE, 19.45, 1.0}};
    task.scenario.outcomes.set(HandCommand::WAM2_CLOSE, GraspMode::empty, GraspMode::WAM2);
  }
  return task;
}

std::vector<std::optional<GraspMode>> true_modes(const Trace& trace) {
  std::vector<std::optional<GraspMode>> modes;
  for (const TraceSample& s : trace.samples) modes.push_back(s.mode);
  return modes;
}

TEST(ImpedanceCalibration, RecoversKnownParametersFromAnEndpointPlantRun) {
  const EndpointPlantConfig plant_config = known_plant();
  const EndpointPlant plant(plant_config);
  const Trace trace = simulate(plant, excitation_task(true), {2.05, 4, 0}, 0.1);
  const ImpedanceParameters initial;  // the paper's defaults: 3 kg, 500 N/m, 50 N s/m
  const CalibrationSummary s = calibrate_impedance(trace, true_modes(trace), initial);
  ASSERT_TRUE(s.solver.converged) << s.BriefReport();
  EXPECT_TRUE(s.mass_fitted);
  const ImpedanceParameters& truth = plant_config.impedance;
  EXPECT_NEAR(s.estimate.wam2_mass_kg / truth.wam2_mass_kg, 1.0, 0.02) << s.BriefReport();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.estimate.stiffness_N_per_m[i] / truth.wam2_stiffness_N_per_m[i], 1.0, 0.02)
        << s.BriefReport();
    EXPECT_NEAR(s.estimate.damping_N_s_per_m[i] / truth.wam2_damping_N_s_per_m[i], 1.0, 0.02)
        << s.BriefReport();
    EXPECT_NEAR(s.estimate.bias_force_N[i], 0.0, 0.1) << s.BriefReport();
    EXPECT_GT(s.standard_error.stiffness_N_per_m[i], 0.0);
  }
}

TEST(ImpedanceCalibration, WithoutHeldSegmentsTheMassIsHeld) {
  const EndpointPlant plant(known_plant());
  const Trace trace =
      simulate(plant, excitation_task(false), {2.05, 4, 0}, 0.1);  // empty throughout
  const CalibrationSummary s = calibrate_impedance(trace, true_modes(trace), ImpedanceParameters{});
  EXPECT_FALSE(s.mass_fitted);
  EXPECT_EQ(s.estimate.wam2_mass_kg, 3.0);
  // Only the ratios are identifiable: K_P2 / m2 comes out right.
  EXPECT_NEAR(s.estimate.stiffness_N_per_m[0] / 3.0, 450.0 / 3.6, 0.02 * 450.0 / 3.6);
}

TEST(ImpedanceCalibration, TheWrittenModelLoadsWithTheEstimate) {
  testing::TempDir dir;
  ImpedanceEstimate estimate{3.3, {410, 420, 430}, {40, 41, 42}, {0.5, -0.25, 1.0}};
  write_calibrated_model(kConfigDir + "/pha_model.yaml", estimate, dir.file("model.yaml"));
  const PhaModel model = PhaModel::load(dir.file("model.yaml"));
  EXPECT_NEAR(model.dynamics[0].A(3, 0), -410.0 / 3.3, 1e-12);
  EXPECT_NEAR(model.dynamics[0].c(4), -0.25 / 3.3, 1e-12);
  EXPECT_NEAR(model.dynamics[0].A(5, 5), -42.0 / 3.3, 1e-12);
}

}  // namespace
}  // namespace handover
