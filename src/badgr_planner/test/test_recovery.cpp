#include "badgr_planner/recovery.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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
  const badgr_planner::LidarModelSettings fp;
  EXPECT_THROW(RotateInPlaceRecovery(1.0, 6.28, fp, 0.5, 0.1, 0.0), std::invalid_argument);        // speed 0
  EXPECT_THROW(RotateInPlaceRecovery(1.0, 6.28, fp, 0.5, 0.1, 0.2, -0.1), std::invalid_argument);  // < 0 m
  EXPECT_THROW(RotateInPlaceRecovery(1.0, 6.28, fp, 0.5, 0.1, 0.2, NAN), std::invalid_argument);
}

namespace {
using badgr_planner::LidarModelSettings;
using badgr_planner::RotationSweep;
using Points = std::vector<Eigen::Vector2f>;

/// A wall across the path at x [m], points every 2 cm for |y| <= 1 m.
Points wallAhead(float x) {
  Points p;
  for (int i = -50; i <= 50; ++i) p.emplace_back(x, 0.02f * i);
  return p;
}
}  // namespace

TEST(RotationSweep, SignedDistanceToTheBareFootprint) {
  // Default footprint 0.51 x 0.43 m (half 0.255 x 0.215), centred on base_link.
  RotationSweep s{LidarModelSettings()};
  EXPECT_NEAR(s.signedDistance({0.5f, 0.0f}, 0.0), 0.245, 1e-6);          // 0.5 - 0.255
  EXPECT_NEAR(s.signedDistance({0.5f, 0.0f}, M_PI / 2), 0.285, 1e-6);     // turned: 0.5 - 0.215
  EXPECT_NEAR(s.signedDistance({0.1f, 0.0f}, 0.0), -0.155, 1e-6);         // inside: 0.1 - 0.255
  EXPECT_NEAR(s.signedDistance({0.555f, 0.515f}, 0.0), std::hypot(0.3, 0.3), 1e-6);  // off the corner
  EXPECT_THROW(RotationSweep(LidarModelSettings(), 0.1, 0.2), std::invalid_argument);  // > 10 deg steps
  EXPECT_THROW(RotationSweep(LidarModelSettings(), -0.1), std::invalid_argument);
}

TEST(RotationSweep, CornerSwingsIntoAWallAhead) {
  // Wall at x = 0.5: the front is 0.245 m from it (> margin 0.2). Turning 0.5 rad swings the front corner to
  // x = 0.255 cos 0.5 + 0.215 sin 0.5 = 0.2238 + 0.1031 = 0.3269: 0.173 m from the wall, inside the margin
  // and closer than now, so blocked both ways (symmetric). A wall at x = 0.6: 0.273 m at worst, free.
  RotationSweep s(LidarModelSettings(), 0.2);
  std::string why;
  EXPECT_TRUE(s.blocked(0.5, wallAhead(0.5f), &why));
  EXPECT_NE(why.find("margin 0.20"), std::string::npos) << why;
  EXPECT_TRUE(s.blocked(-0.5, wallAhead(0.5f)));
  EXPECT_FALSE(s.blocked(0.5, wallAhead(0.6f)));
  EXPECT_FALSE(s.blocked(-0.5, wallAhead(0.6f)));
  // A 1.4 rad turn passes the corner's worst yaw, atan(0.215 / 0.255) = 0.70 rad, where the corner reaches
  // x = the half-diagonal 0.3335: a wall at 0.6 stays 0.6 - 0.3335 = 0.2665 > 0.2 away (free, 0.2675 at
  // the nearest 10-deg step), one at 0.52 comes within 0.1865 (blocked).
  EXPECT_FALSE(s.blocked(1.4, wallAhead(0.6f)));
  EXPECT_TRUE(s.blocked(1.4, wallAhead(0.52f)));
}

TEST(RotationSweep, APointAlreadyWithinTheMarginBlocksOnlyIfTheTurnComesCloser) {
  // A post at (0.2, 0.4), front-left: 0.4 - 0.215 = 0.185 m from the side, already inside the 0.2 margin.
  // Turning left 0.5 rad swings the front-left corner towards it (0.117 m at 0.33 rad): blocked. Turning
  // right moves the side away (0.213, 0.228, 0.232 m at the 3 steps): free.
  RotationSweep s(LidarModelSettings(), 0.2);
  const Points post{{0.2f, 0.4f}};
  EXPECT_NEAR(s.signedDistance(post[0], 0.0), 0.185, 1e-6);
  EXPECT_TRUE(s.blocked(0.5, post));
  EXPECT_FALSE(s.blocked(-0.5, post));
  // Far points and non-finite returns are ignored.
  EXPECT_FALSE(s.blocked(0.5, Points{{2.0f, 0.0f}, {NAN, 0.1f}}));
}

TEST(RotationSweep, DefaultClearanceIsSmallerThanThePlanningMargin) {
  // Seen in sim_wall_lidar with the sum reduction: a wall corner at (0.44, -0.28) is hypot(0.185, 0.065) =
  // 0.196 m from the footprint, and turning left 10 deg brings it to 0.19 m. With a 0.2 m clearance (the
  // planning margin, which the robot is already inside) that blocks a harmless turn; the default 0.1 m
  // does not. The wall at 0.5 m ahead (0.173 m at worst) does not block with 0.1 either, one at 0.4 m
  // (0.4 - 0.3335 = 0.067 m at the worst yaw) does.
  const Points corner{{0.44f, -0.28f}};
  EXPECT_TRUE(RotationSweep(LidarModelSettings(), 0.2).blocked(0.5, corner));
  RotationSweep s{LidarModelSettings()};
  EXPECT_FALSE(s.blocked(0.5, corner));
  EXPECT_FALSE(s.blocked(0.5, wallAhead(0.5f)));
  EXPECT_TRUE(s.blocked(1.0, wallAhead(0.4f)));
  EXPECT_TRUE(s.blocked(-1.0, wallAhead(0.4f)));
}

TEST(Recovery, BlockedTowardsTheGoalTurnsTheOtherWay) {
  // Goal on the left, the post of the previous test at the front-left: the left turn is blocked, the
  // recovery turns right instead (one reversal), at the full rate (clearance 0.2 m as in that test).
  // max_backup_m 0: the paper's rotate-only policy (the back-up has its own tests below).
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2, 0.2, 0.0);
  const Points post{{0.2f, 0.4f}};
  ASSERT_TRUE(r.update(false, 0.5, 0.25, post));
  EXPECT_EQ(r.state(), RecoveryState::kRotating);
  EXPECT_FLOAT_EQ(r.action()(1), -1.0f);
  EXPECT_EQ(r.reversals(), 1);
  EXPECT_NE(r.reason().find("turning right instead"), std::string::npos) << r.reason();
  // Still free to the right: keeps turning right.
  ASSERT_TRUE(r.update(false, 0.5, 0.25, post));
  EXPECT_FLOAT_EQ(r.action()(1), -1.0f);
  EXPECT_NEAR(r.rotated_rad(), 0.5, 1e-12);
  // Now the mirrored post at (0.2, -0.4) blocks the right turn too: both ways tried, trapped, stopped.
  ASSERT_TRUE(r.update(false, 0.5, 0.25, Points{{0.2f, -0.4f}}));
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  EXPECT_FLOAT_EQ(r.action()(1), 0.0f);
  EXPECT_NE(r.reason().find("blocked both ways"), std::string::npos) << r.reason();
  // A free path ends it.
  EXPECT_FALSE(r.update(true, 0.5, 0.25, Points{}));
  EXPECT_EQ(r.state(), RecoveryState::kNone);
  EXPECT_TRUE(r.reason().empty());
}

TEST(Recovery, BlockedBothWaysAtOnceIsTrappedWithoutMoving) {
  // Wall 0.5 m ahead, clearance 0.2 m (see CornerSwingsIntoAWallAhead): neither turn is safe, so the robot
  // never rotates (rotate-only: max_backup_m 0).
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2, 0.2, 0.0);
  ASSERT_TRUE(r.update(false, -0.3, 0.25, wallAhead(0.5f)));
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  EXPECT_FLOAT_EQ(r.action()(0), 0.0f);
  EXPECT_FLOAT_EQ(r.action()(1), 0.0f);
  EXPECT_DOUBLE_EQ(r.rotated_rad(), 0.0);
  EXPECT_NE(r.reason().find("right: "), std::string::npos) << r.reason();  // the goal side, tried first
  EXPECT_NE(r.reason().find("left: "), std::string::npos) << r.reason();
  // With the wall at 0.6 m the rotation is safe: the robot turns towards the goal (right).
  RotateInPlaceRecovery r2(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2);
  ASSERT_TRUE(r2.update(false, -0.3, 0.25, wallAhead(0.6f)));
  EXPECT_EQ(r2.state(), RecoveryState::kRotating);
  EXPECT_FLOAT_EQ(r2.action()(1), -1.0f);
}

TEST(Recovery, SweepCoversAtLeastSweepTime) {
  // At 10 Hz the period's rotation is 0.1 rad, but the check covers max(0.1 s, sweep_time 0.5 s) x 1 rad/s
  // = 0.5 rad: the wall at 0.5 m (blocked within 0.5 rad, clear within 0.1 rad: the corner reaches
  // 0.255 cos 0.1 + 0.215 sin 0.1 = 0.2752, 0.225 m from the wall) still traps (clearance 0.2 m).
  RotationSweep s(LidarModelSettings(), 0.2);
  EXPECT_FALSE(s.blocked(0.1, wallAhead(0.5f)));
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2, 0.2, 0.0);
  r.update(false, 0.3, 0.1, wallAhead(0.5f));
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  // sweep_time 0: only the period's 0.1 rad is checked: it rotates.
  RotateInPlaceRecovery r0(1.0, 6.283185307179586, LidarModelSettings(), 0.0, 0.2);
  r0.update(false, 0.3, 0.1, wallAhead(0.5f));
  EXPECT_EQ(r0.state(), RecoveryState::kRotating);
  EXPECT_THROW(RotateInPlaceRecovery(1.0, 6.28, LidarModelSettings(), -1.0), std::invalid_argument);
}

namespace {
/// A wall behind the robot at x (< 0) [m], points every 2 cm for |y| <= 1 m.
Points wallBehind(float x) { return wallAhead(x); }

Points concat(Points a, const Points& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

TEST(RotationSweep, ReversingTowardsAWallBehind) {
  // Wall behind at x = -0.5: the rear (x = -0.255) is 0.245 m from it. Backing up 0.04 m leaves 0.205 m
  // (free with the 0.2 m clearance), 0.05 m leaves 0.195 m (blocked). A wall ahead never blocks reversing
  // (the footprint moves away from it), and 0 m is never blocked.
  RotationSweep s(LidarModelSettings(), 0.2);
  EXPECT_FALSE(s.blockedReversing(0.04, wallBehind(-0.5f)));
  std::string why;
  EXPECT_TRUE(s.blockedReversing(0.05, wallBehind(-0.5f), &why));
  EXPECT_NE(why.find("after backing up 0.05 m"), std::string::npos) << why;
  EXPECT_FALSE(s.blockedReversing(0.5, wallAhead(0.3f)));
  EXPECT_FALSE(s.blockedReversing(0.0, wallBehind(-0.3f)));
  EXPECT_THROW(s.blockedReversing(-0.1, wallBehind(-0.5f)), std::invalid_argument);
}

TEST(Recovery, BlockedBothWaysBacksUpThenTurns) {
  // The wall 0.5 m ahead blocks both turns (clearance 0.2 m, see CornerSwingsIntoAWallAhead): the robot backs
  // up at 0.2 m/s, 0.05 m in a 0.25 s period (its rear checked over the 0.5 s sweep time: 0.1 m, free with
  // nothing behind). The scan then shows the wall 0.55 m ahead, where the 0.5 rad sweep comes no closer than
  // 0.55 - 0.3269 = 0.223 m: free, so it turns towards the goal (right) and keeps what it backed up.
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2);  // back-up 0.3 m at 0.2
  ASSERT_TRUE(r.update(false, -0.3, 0.25, wallAhead(0.5f)));
  EXPECT_EQ(r.state(), RecoveryState::kRotating);
  EXPECT_TRUE(r.backing_up());
  EXPECT_FLOAT_EQ(r.action()(0), -0.2f);
  EXPECT_FLOAT_EQ(r.action()(1), 0.0f);
  EXPECT_NEAR(r.backed_up_m(), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(r.rotated_rad(), 0.0);
  EXPECT_NE(r.reason().find("backing up: rotating in place is blocked both ways"), std::string::npos)
      << r.reason();
  ASSERT_TRUE(r.update(false, -0.3, 0.25, wallAhead(0.55f)));
  EXPECT_FALSE(r.backing_up());
  EXPECT_FLOAT_EQ(r.action()(0), 0.0f);
  EXPECT_FLOAT_EQ(r.action()(1), -1.0f);
  EXPECT_NEAR(r.rotated_rad(), 0.25, 1e-12);
  EXPECT_NEAR(r.backed_up_m(), 0.05, 1e-12);
  // A free path ends the recovery and clears the back-up.
  EXPECT_FALSE(r.update(true, -0.3, 0.25, wallAhead(0.55f)));
  EXPECT_DOUBLE_EQ(r.backed_up_m(), 0.0);
}

TEST(Recovery, BackUpIsBoundedByMaxBackup) {
  // A scan that never changes (the wall stays 0.5 m ahead): 0.3 m / 0.05 m = 6 periods of backing up, both
  // turns retried after each, then trapped, stopped, saying how far it backed up.
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2, 0.2, 0.3);
  int backing = 0;
  while (r.update(false, 0.3, 0.25, wallAhead(0.5f)) && r.state() == RecoveryState::kRotating) {
    EXPECT_TRUE(r.backing_up());
    ++backing;
    ASSERT_LT(backing, 20);
  }
  EXPECT_EQ(backing, 6);
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  EXPECT_FALSE(r.backing_up());
  EXPECT_FLOAT_EQ(r.action()(0), 0.0f);
  EXPECT_FLOAT_EQ(r.action()(1), 0.0f);
  EXPECT_NEAR(r.backed_up_m(), 0.3, 1e-9);
  EXPECT_NE(r.reason().find("after backing up 0.30 m"), std::string::npos) << r.reason();
}

TEST(Recovery, BlockedBehindTooIsTrapped) {
  // Walls 0.5 m ahead and 0.3 m behind (the rear 0.045 m from it, already inside the clearance: backing up
  // comes closer): no turn and no back-up is safe, so the robot never moves.
  RotateInPlaceRecovery r(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.2);
  ASSERT_TRUE(r.update(false, 0.3, 0.25, concat(wallAhead(0.5f), wallBehind(-0.3f))));
  EXPECT_EQ(r.state(), RecoveryState::kTrapped);
  EXPECT_FLOAT_EQ(r.action()(0), 0.0f);
  EXPECT_DOUBLE_EQ(r.backed_up_m(), 0.0);
  EXPECT_NE(r.reason().find("and so is backing up"), std::string::npos) << r.reason();
}

TEST(Recovery, TheWallStopOfTheRunnerEpisode) {
  // Like the trapped episode in sim_wall_lidar.test's world (design.md, recovery_backup_m): the wall
  // 0.42 m ahead, the front 0.165 m from it (inside the 0.2 m planning margin, outside the 0.1 m
  // clearance). A 0.5 rad turn either way brings the corner to 0.2238 + 0.1031 = 0.3269 m: 0.093 m from the
  // wall, blocked. The rotate-only policy is trapped there; with the default back-up the robot reverses
  // 0.05 m, and from 0.47 m (0.143 m at the sweep's worst) it turns.
  RotateInPlaceRecovery paper(1.0, 6.283185307179586, LidarModelSettings(), 0.5, 0.1, 0.2, 0.0);
  ASSERT_TRUE(paper.update(false, -0.3, 0.25, wallAhead(0.42f)));
  EXPECT_EQ(paper.state(), RecoveryState::kTrapped);
  RotateInPlaceRecovery r;  // the defaults: 1 rad/s, clearance 0.1 m, back-up 0.3 m at 0.2 m/s
  ASSERT_TRUE(r.update(false, -0.3, 0.25, wallAhead(0.42f)));
  EXPECT_TRUE(r.backing_up());
  EXPECT_FLOAT_EQ(r.action()(0), -0.2f);
  ASSERT_TRUE(r.update(false, -0.3, 0.25, wallAhead(0.47f)));
  EXPECT_FALSE(r.backing_up());
  EXPECT_FLOAT_EQ(r.action()(1), -1.0f);
}
