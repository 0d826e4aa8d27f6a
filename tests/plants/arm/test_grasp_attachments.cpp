#include <gtest/gtest.h>

#include "plants/arm/grasp_attachments.hpp"

namespace handover {
namespace {

using C = HandCommand;
using M = GraspMode;

TEST(GraspAttachments, ModesFixWam2sHandAndBothFixesWam1s) {
  EXPECT_EQ(attachments_at_start(M::empty), (GraspAttachments{false, false}));
  EXPECT_EQ(attachments_at_start(M::WAM2), (GraspAttachments{false, true}));
  EXPECT_EQ(attachments_at_start(M::both), (GraspAttachments{true, true}));
}

// The scenarios of configs/task.yaml, command by command.
TEST(GraspAttachments, TransferHandsTheObjectFromWam1ToWam2) {
  GraspAttachments hands = attachments_at_start(M::empty);
  hands = attachments_after(C::WAM1_CLOSE, M::empty, hands);
  EXPECT_EQ(hands, (GraspAttachments{true, false}));
  hands = attachments_after(C::WAM2_CLOSE, M::both, hands);
  EXPECT_EQ(hands, (GraspAttachments{true, true}));
  hands = attachments_after(C::WAM1_OPEN, M::WAM2, hands);
  EXPECT_EQ(hands, (GraspAttachments{false, true}));
  hands = attachments_after(C::WAM2_OPEN, M::empty, hands);
  EXPECT_EQ(hands, (GraspAttachments{false, false}));
}

TEST(GraspAttachments, StuckLeavesTheObjectInWam1sHand) {
  GraspAttachments hands{true, true};
  hands = attachments_after(C::WAM1_OPEN, M::both, hands);
  hands = attachments_after(C::WAM2_OPEN, M::empty, hands);
  EXPECT_EQ(hands, (GraspAttachments{true, false}));
}

TEST(GraspAttachments, MissedAndSlippedDropTheObjectAtWam1Open) {
  EXPECT_EQ(attachments_after(C::WAM1_OPEN, M::empty, {true, false}),
            (GraspAttachments{false, false}));  // missed: WAM2 never closed on it
  EXPECT_EQ(attachments_after(C::WAM1_OPEN, M::empty, {true, true}),
            (GraspAttachments{false, false}));  // slipped through WAM2's hand
}

}  // namespace
}  // namespace handover
