#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "plants/arm/two_arm_plant_config.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

std::string shipped_text() {
  std::ifstream file(kConfigDir + "/plant_arm.yaml");
  return {std::istreambuf_iterator<char>(file), {}};
}

TEST(TwoArmPlantConfig, ShippedFileLoadsWithTheCompactBasePose) {
  const TwoArmPlantConfig config = TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml");
  EXPECT_EQ(config.wam1.name, "wam1");
  EXPECT_TRUE(config.wam1.base_in_world.isApprox(Eigen::Isometry3d::Identity()));
  // plant_arm.yaml's base replaces arm_wam2.yaml's (1.0, 0, 0).
  EXPECT_TRUE(config.wam2.base_in_world.translation().isApprox(Eigen::Vector3d(0.8, 0, 0)));
  EXPECT_NEAR(config.wam2.base_in_world.linear()(0, 0), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(config.grasp.stiffness_N_per_m, 5000.0);
  EXPECT_DOUBLE_EQ(config.control_period_s, 0.002);
  EXPECT_DOUBLE_EQ(config.controller.model_mass_scale, 1.03);
}

// A copy elsewhere must name its arm files from the shipped folder, so make them absolute.
std::string relocated(const std::string& text) {
  std::string out =
      std::regex_replace(text, std::regex("file: arm_"), "file: " + kConfigDir + "/arm_");
  return std::regex_replace(out, std::regex("controller_file: "),
                            "controller_file: " + kConfigDir + "/");
}

TEST(TwoArmPlantConfig, ErrorsNameFileLineAndField) {
  const testing::TempDir directory;
  const std::string text =
      std::regex_replace(relocated(shipped_text()), std::regex("stiffness_N_per_m: 5000.0"),
                         "stiffness_N_per_m: -5.0");
  const std::string path = directory.write("plant.yaml", text);
  try {
    TwoArmPlantConfig::load(path);
    FAIL() << "a negative grasp stiffness was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    const std::string before = text.substr(0, text.find("stiffness_N_per_m: -5.0"));
    EXPECT_EQ(e.line(), 1 + std::count(before.begin(), before.end(), '\n'));
    EXPECT_EQ(e.field(), "grasp.stiffness_N_per_m");
  }
}

TEST(TwoArmPlantConfig, RejectsUnknownKeys) {
  const testing::TempDir directory;
  const std::string path =
      directory.write("plant.yaml", relocated(shipped_text()) + "grasp_stiffness: 1\n");
  EXPECT_THROW(TwoArmPlantConfig::load(path), InputError);
}

}  // namespace
}  // namespace handover
