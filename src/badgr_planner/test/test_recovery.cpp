#include "badgr_planner/recovery.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using badgr_planner::RecoveryState;
using badgr_planner::RotateInPlaceRecovery;

TEST(Recovery, FreePathNeverOverrides) {
  RotateInPlaceRecovery r(1.0);
  EXPECT_FALSE(r.update(true, 0.3, 0.25));
  EXPECT_EQ(r.state(), RecoveryState::kNone);
  EXPECT_DOUBLE_EQ(r.rotated_rad(), 0.0);
}

TEST(Recovery, RotatesTowardsTheGoalSideAndKeepsTheDirection) {
  RotateInPlaceRecovery r(0.8);
  ASSERT_TRUE(r.update(false, -0.2, 0.25));  // goal to the right: clockwise
  EXPECT_EQ(r.state(), RecoveryState::kRotating);
  EXPECT_FLOAT_EQ(r.action()(0), 0.0f);
  EXPECT_FLOAT_EQ(r.action()(1), -0.8f);
  ASSERT_TRUE(r.update(false, +2.0, 0.25));  // the bearing changes sign while turning: keep turning right
  EXPECT_FLOAT_EQ(r.action()(1), -0.8f);
  EXPECT_NEAR(r.rotated_rad(), 0.4, 1e-12);  // 2 periods x 0.25 s x 0.8 rad/s
}

TEST(Recovery, FullTurnWithoutAFreePathIsTrapped) {
  // 1 rad/s at 4 Hz: 0.25 rad a period; 2 pi needs ceil(25.13) = 26 periods of rotation.
  RotateInPlaceRecovery r(1.0);
  int rotating = 0;
  while (r.update(false, 0.1, 0.25) && r.state() == RecoveryState::kRotating) ++rotating;
  EXPECT_EQ(rotating, 26);
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  EXPECT_FLOAT_EQ(r.action()(1), 0.0f);  // trapped: stopped
  EXPECT_TRUE(r.update(false, 0.1, 0.25));
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  // A free path (the scene changed) ends the recovery.
  EXPECT_FALSE(r.update(true, 0.1, 0.25));
  EXPECT_EQ(r.state(), RecoveryState::kNone);
}

TEST(Recovery, FreePathResetsTheCount) {
  RotateInPlaceRecovery r(1.0);
  r.update(false, 1.0, 0.25);
  r.update(false, 1.0, 0.25);
  EXPECT_FALSE(r.update(true, 1.0, 0.25));
  r.update(false, -1.0, 0.25);  // a new recovery picks its direction anew
  EXPECT_FLOAT_EQ(r.action()(1), -1.0f);
  EXPECT_NEAR(r.rotated_rad(), 0.25, 1e-12);
}

TEST(Recovery, RejectsBadSettings) {
  EXPECT_THROW(RotateInPlaceRecovery(0.0), std::invalid_argument);
  EXPECT_THROW(RotateInPlaceRecovery(1.0, -1.0), std::invalid_argument);
}
