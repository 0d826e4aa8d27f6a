#include <gtest/gtest.h>

#include "plants/bullet/contact_mode.hpp"

namespace handover {
namespace {

TEST(ContactMode, CarryingHandsGiveWam2sMode) {
  EXPECT_EQ(carrying_mode(false, false), GraspMode::empty);
  EXPECT_EQ(carrying_mode(true, false), GraspMode::empty);  // WAM1 alone: WAM2 is empty
  EXPECT_EQ(carrying_mode(false, true), GraspMode::WAM2);
  EXPECT_EQ(carrying_mode(true, true), GraspMode::both);
}

TEST(ContactMode, AChangeCountsOnlyOnceItHasHeldForTheDebounceTime) {
  const ContactModeConfig config{2.0, 0.1};
  ContactModeReader reader(config, GraspMode::empty);
  const double dt = 0.002;
  // A 50 ms flicker of WAM2's contact is not a grasp.
  for (int k = 0; k < 25; ++k) EXPECT_EQ(reader.update(k * dt, 0.0, 30.0), GraspMode::empty);
  EXPECT_EQ(reader.update(0.05, 0.0, 0.0), GraspMode::empty);
  // Held: the mode changes exactly debounce_s after the contact began, not before.
  double changed_at = -1.0;
  for (int k = 50; k < 200 && changed_at < 0.0; ++k)
    if (reader.update(k * dt, 30.0, 1.5 + 30.0) == GraspMode::both) changed_at = k * dt;
  EXPECT_NEAR(changed_at, 0.1 + config.debounce_s, 1e-9);
  // Below the threshold the pads do not carry.
  for (int k = 200; k < 300; ++k) reader.update(k * dt, 30.0, 1.9);
  EXPECT_EQ(reader.mode(), GraspMode::empty);
}

}  // namespace
}  // namespace handover
