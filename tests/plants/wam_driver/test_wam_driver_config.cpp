#include <gtest/gtest.h>

#include "plants/wam_driver/simulated_wam/simulated_wam_config.hpp"
#include "plants/wam_driver/wam_driver_config.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

TEST(WamDriverConfig, ShippedFileLoadsWam2AndTheSimulatedArmsController) {
  const WamDriverConfig config = WamDriverConfig::load(kConfigDir + "/wam_driver.yaml");
  EXPECT_EQ(config.product_manager_config, "");
  EXPECT_EQ(config.wam2.name, "wam2");
  EXPECT_TRUE(config.wam2.base_in_world.translation().isApprox(Eigen::Vector3d(1.0, 0, 0)));
  const ImpedanceControllerConfig simulated =
      load_impedance_controller_config(kConfigDir + "/impedance_controller.yaml");
  EXPECT_EQ(config.controller.gains.stiffness(), simulated.gains.stiffness());
  EXPECT_EQ(config.controller.gains.damping(), simulated.gains.damping());
  EXPECT_DOUBLE_EQ(config.control_period_s, 0.002);
  EXPECT_DOUBLE_EQ(config.sample_period_s, 0.1);
  EXPECT_TRUE(config.hand);
  // A 60 s task at 500 Hz, and a second's margin.
  EXPECT_EQ(config.recorder_capacity(60.0), 30501u);
}

ConfigMap shipped_with(const std::string& replace, const std::string& by) {
  std::string text = "product_manager_config: \"\"\nwam2: {file: " + kConfigDir +
                     "/arm_wam2.yaml}\ncontroller_file: " + kConfigDir +
                     "/impedance_controller.yaml\ncontrol_period_s: 0.002\nsample_period_s: 0.1\n"
                     "approach_velocity_rad_per_s: 0.5\napproach_acceleration_rad_per_s2: 0.5\n"
                     "hand: true\nreading_timeout_s: 1.0\n";
  text.replace(text.find(replace), replace.size(), by);
  return ConfigMap::load_text(text, "driver.yaml");
}

TEST(WamDriverConfig, ErrorsNameFileLineAndField) {
  EXPECT_EQ(testing::input_error_message([] {
              WamDriverConfig::read(shipped_with("sample_period_s: 0.1", "sample_period_s: 0.001"));
            }),
            "driver.yaml:5: field 'sample_period_s': must not be shorter than control_period_s");
  EXPECT_NE(testing::input_error_message([] {
              WamDriverConfig::read(shipped_with("hand: true", "hand: true\nspeed: 3"));
            }).find("speed"),
            std::string::npos);
}

TEST(WamDriverConfig, TheSimulatedOneNamesTheSimulatedWamBesideIt) {
  const WamDriverConfig config = WamDriverConfig::load(kConfigDir + "/wam_driver_simulated.yaml");
  EXPECT_EQ(config.product_manager_config, kConfigDir + "/simulated_wam.yaml");
  const SimulatedWamConfig simulated = SimulatedWamConfig::load(config.product_manager_config);
  // The driver's model of WAM2 is the simulated world's WAM2.
  EXPECT_TRUE(config.wam2.base_in_world.isApprox(simulated.world.wam2.base_in_world));
  EXPECT_EQ(simulated.task_file, kConfigDir + "/task_arm.yaml");
  EXPECT_FALSE(simulated.faults.estop_at_s.has_value());
  EXPECT_EQ(simulated.faults.dropped_ticks, 0);
}

TEST(SimulatedWamConfig, ErrorsNameFileLineAndField) {
  const std::string head = "plant_file: " + kConfigDir +
                           "/plant_arm.yaml\ntask_file: " + kConfigDir + "/task_arm.yaml\n";
  EXPECT_EQ(
      testing::input_error_message([&] {
        SimulatedWamConfig::read(
            ConfigMap::load_text(head + "faults:\n  dropped_ticks: -1\n", "sim.yaml"));
      }),
      "sim.yaml:4: field 'faults.dropped_ticks': value -1 outside the allowed range [0, 1e+06]");
  EXPECT_NE(
      testing::input_error_message([&] {
        SimulatedWamConfig::read(ConfigMap::load_text(head + "faults: {estop_s: 2}\n", "sim.yaml"));
      }).find("estop_s"),
      std::string::npos);
}

}  // namespace
}  // namespace handover
