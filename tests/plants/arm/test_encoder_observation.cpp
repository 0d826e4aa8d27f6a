#include <gtest/gtest.h>

#include "plants/arm/encoder_observation.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// An encoder reads whole counts: the true angle plus the trial's offset, rounded to the nearest
// count (not truncated): n + f counts read n for |f| < 1/2 and n ± 1 beyond, either side of zero.
TEST(EncoderAngles, ReadTheNearestWholeCountOfTheOffsetAngle) {
  const Wam4Parameters arm = load_wam4_parameters(kConfigDir + "/arm_wam2.yaml");
  const JointVector offset(0.002, -0.001, 0.0005, 0.0);
  const Eigen::Vector4d counts(1000.0, -2000.0, 300.0, -5.0);  // whole counts n per joint
  const Eigen::Vector4d fraction(0.3, 0.7, -0.3, -0.7);        // of a count past n
  const Eigen::Vector4d expected_counts(1000.0, -1999.0, 300.0, -6.0);
  JointVector truth, expected;
  for (int j = 0; j < kArmJointCount; ++j) {
    const double per_rad = arm.joints[j].encoder_counts_per_rad;
    ASSERT_GT(per_rad, 1000.0) << "joint " << j + 1;
    truth(j) = (counts(j) + fraction(j)) / per_rad - offset(j);
    expected(j) = expected_counts(j) / per_rad;
  }
  const JointVector measured = encoder_angles(arm, truth, offset);
  for (int j = 0; j < kArmJointCount; ++j)
    EXPECT_NEAR(measured(j), expected(j), 1e-12) << "joint " << j + 1;
}

}  // namespace
}  // namespace handover
