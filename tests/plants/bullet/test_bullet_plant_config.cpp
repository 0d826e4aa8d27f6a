#include <gtest/gtest.h>

#include <fstream>

#include "plants/bullet/bullet_plant_config.hpp"
#include "support/input_error.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

TEST(BulletPlantConfig, ShippedFileGivesEachFailureScenarioItsCause) {
  const BulletPlantConfig config = BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml");
  EXPECT_DOUBLE_EQ(config.arms.control_period_s, 0.002);  // from plant_arm.yaml
  EXPECT_GT(config.scenarios.at("missed").wam2_encoder_offset_rad.norm(), 0.0);
  EXPECT_TRUE(config.scenarios.at("stuck").wam1_stuck_closed);
  // slipped: WAM2 alone cannot hold 2.05 kg at the largest friction of the randomisation.
  EXPECT_LT(config.randomisation.friction_high * config.scenarios.at("slipped").wam2_grip_force_N,
            2.05 * 9.81 / 2.0);
}

TEST(BulletPlantConfig, BadValuesNameFileLineAndField) {
  std::ifstream shipped(kConfigDir + "/plant_bullet.yaml");
  std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
  text.replace(text.find("friction: [0.6, 1.0]"), 20, "friction: [1.0, 0.6]");
  text.replace(text.find("plant_arm.yaml"), 14, kConfigDir + "/plant_arm.yaml");
  const testing::TempDir dir;
  const std::string path = dir.write("plant_bullet.yaml", text);
  const std::string message = testing::input_error_message([&] { BulletPlantConfig::load(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("randomisation.friction"), std::string::npos) << message;
  EXPECT_NE(message.find("low <= high"), std::string::npos) << message;
}

}  // namespace
}  // namespace handover
