#include <gtest/gtest.h>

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

}  // namespace
}  // namespace handover
