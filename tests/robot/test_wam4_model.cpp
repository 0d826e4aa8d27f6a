#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "core/text_file.hpp"
#include "robot/wam4_model.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

std::string shipped_text(const std::string& name) {
  return read_text_file(kConfigDir + "/arm_" + name + ".yaml");
}

// The error a shipped file gives after replacing `from` by `to` in its text.
std::string error_after_edit(const std::string& from, const std::string& to) {
  std::string text = shipped_text("wam1");
  const size_t at = text.find(from);
  if (at == std::string::npos) return "edit not applied: " + from;
  text.replace(at, from.size(), to);
  try {
    wam4_parameters_schema().read(ConfigMap::load_text(text, "arm.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Wam4Parameters, ShippedArmsHoldWam4mdsNumbers) {
  const Wam4Parameters wam1 = load_wam4_parameters(kConfigDir + "/arm_wam1.yaml");
  EXPECT_EQ(wam1.name, "wam1");
  EXPECT_EQ(wam1.joints[2].dh.a_m, 0.045);
  EXPECT_EQ(wam1.joints[2].dh.d_m, 0.550);
  EXPECT_EQ(wam1.joints[3].dh.a_m, -0.045);
  EXPECT_DOUBLE_EQ(wam1.joints[0].dh.alpha_rad, -std::numbers::pi / 2);
  EXPECT_EQ(wam1.tool.d_m, 0.36);
  EXPECT_EQ(wam1.joints[0].link.mass_kg, 10.7677);
  EXPECT_EQ(wam1.joints[3].link.center_of_mass_m, Eigen::Vector3d(0.01095, -0.00003, 0.14054));
  EXPECT_EQ(wam1.joints[1].link.inertia_about_center_of_mass_kg_m2(1, 2), -0.00181920);
  EXPECT_EQ(wam1.lower_limits_rad(), JointVector(-2.6, -2.0, -2.8, -0.9));
  EXPECT_EQ(wam1.upper_limits_rad(), JointVector(2.6, 2.0, 2.8, 3.1));
  EXPECT_EQ(wam1.torque_limits_N_m(), JointVector(25, 20, 15, 15));
  EXPECT_EQ(wam1.payload.mass_kg, 1.2);
  EXPECT_TRUE(wam1.base_in_world.isApprox(Eigen::Isometry3d::Identity()));

  const Wam4Parameters wam2 = load_wam4_parameters(kConfigDir + "/arm_wam2.yaml");
  EXPECT_EQ(wam2.name, "wam2");
  EXPECT_EQ(wam2.base_in_world.translation(), Eigen::Vector3d(1.0, 0.0, 0.0));
  // Turned half a turn: its forward (+x) faces WAM1, its up stays up.
  EXPECT_LT(
      (wam2.base_in_world.linear() * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitX()).norm(),
      1e-15);
  EXPECT_LT(
      (wam2.base_in_world.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(),
      1e-15);
}

TEST(Wam4Parameters, ErrorsNameTheFieldAndLine) {
  EXPECT_EQ(error_after_edit("    torque_limit_N_m: 25.0\n",
                             "    torque_limit_N_m: 25.0\n    "
                             "toque: 1\n"),
            "arm.yaml:25: field 'joints[0].toque': unknown key");
  EXPECT_EQ(error_after_edit("mass_kg: 3.8749", "mass_kg: -3.8749"),
            "arm.yaml:30: field 'joints[1].link.mass_kg': value -3.8749 outside the allowed "
            "range [0.001, 100]");
  EXPECT_EQ(
      error_after_edit("limits_rad: [-0.9, 3.1]", "limits_rad: [3.1, -0.9]"),
      "arm.yaml:62: field 'joints[3].limits_rad': expected [lower, upper] with lower < upper");
  EXPECT_EQ(error_after_edit("- [0.00027172, 0.01377875, -0.00181920]",
                             "- [0.00127172, 0.01377875, -0.00181920]"),
            "arm.yaml:33: field 'joints[1].link.inertia_about_center_of_mass_kg_m2': inertia "
            "tensor must be symmetric");
  EXPECT_EQ(error_after_edit("- [0.0, 0.0, 0.00122]", "- [0.0, 0.0, 0.005]"),
            "arm.yaml:76: field 'payload.inertia_about_center_of_mass_kg_m2': principal moments "
            "of inertia violate the triangle inequality");
  EXPECT_EQ(error_after_edit("yaw_deg: 0.0}", "yaw_deg: 0.0, roll_deg: 1}"),
            "arm.yaml:4: field 'base.roll_deg': unknown key");
}

TEST(Wam4Parameters, ScaledMassesScaleInertiaToo) {
  const Wam4Parameters wam1 = load_wam4_parameters(kConfigDir + "/arm_wam1.yaml");
  const Wam4Parameters heavier = with_scaled_masses(wam1, 1.05);
  for (int i = 0; i < kArmJointCount; ++i) {
    EXPECT_DOUBLE_EQ(heavier.joints[i].link.mass_kg, 1.05 * wam1.joints[i].link.mass_kg);
    EXPECT_TRUE(heavier.joints[i].link.inertia_about_center_of_mass_kg_m2.isApprox(
        1.05 * wam1.joints[i].link.inertia_about_center_of_mass_kg_m2));
    EXPECT_EQ(heavier.joints[i].link.center_of_mass_m, wam1.joints[i].link.center_of_mass_m);
  }
  EXPECT_DOUBLE_EQ(heavier.payload.mass_kg, 1.26);
}

}  // namespace
}  // namespace handover
