// Each rule of the IMU collision detector alone (imu_rules.hpp); test_imu_collision.cpp runs them composed.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>

#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/core/imu_rules.hpp"

using badgr_drivers::CommandInForce;
using badgr_drivers::ImpactLatch;
using badgr_drivers::ImuCollisionConfig;
using badgr_drivers::ImuEventKind;
using badgr_drivers::ImuWindowSample;
using badgr_drivers::ImuWindowStats;
using badgr_drivers::StallTimer;
using badgr_drivers::TimedValue;
using Eigen::Vector3d;

namespace {
const double kG = 9.81;

CommandInForce forward(double speed_mps) {
  CommandInForce c;
  c.speed_mps = speed_mps;
  c.dir = 1;
  return c;
}

// The quiet rule's thresholds, window 0.5 s.
ImuCollisionConfig quietConfig(double gyro_radps, double accel_mps2, double moving_radps) {
  ImuCollisionConfig c;
  c.quiet_gyro_radps = gyro_radps;
  c.quiet_accel_mps2 = accel_mps2;
  c.moving_gyro_radps = moving_radps;
  c.quiet_window_s = 0.5;
  return c;
}
}  // namespace

TEST(ImuRules, WindowStatsSplitsByAge) {
  ImuCollisionConfig c;  // tilt 0.5 s, quiet 0.5 s (before: 0.5 to 1 s)
  c.quiet_window_s = 0.5;
  std::deque<ImuWindowSample> s;
  // Ages at t = 1.0: 0.75, 0.25, 0.0625, 0.
  s.push_back({0.25, Vector3d(0, 0, 8.0), 0.4, 1.0, -0.5});
  s.push_back({0.75, Vector3d(0, 0, 10.0), 0.1, 2.0, -0.25});
  s.push_back({0.9375, Vector3d(0, 0, 9.0), 0.2, 3.0, -0.125});
  s.push_back({1.0, Vector3d(0, 0, 11.0), 0.3, 4.0, -0.0625});
  const ImuWindowStats w = badgr_drivers::windowStats(s, 1.0, 0.1, c);
  EXPECT_DOUBLE_EQ(w.dv_x_mps, -0.1875);                // ages < 0.1: -0.125 - 0.0625
  EXPECT_DOUBLE_EQ(w.gravity_mps2.z(), 10.0);           // ages < 0.5: (10 + 9 + 11) / 3
  EXPECT_EQ(w.quiet_samples, 3);
  EXPECT_NEAR(w.gyro_quiet_radps, 0.2, 1e-15);          // (0.1 + 0.2 + 0.3) / 3
  EXPECT_DOUBLE_EQ(w.accel_quiet_mps2, 3.0);            // (2 + 3 + 4) / 3
  EXPECT_EQ(w.before_samples, 1);                       // age 0.75 in [0.5, 1)
  EXPECT_DOUBLE_EQ(w.gyro_before_radps, 0.4);
  const ImuWindowStats none = badgr_drivers::windowStats({}, 1.0, 0.1, c);
  EXPECT_EQ(none.gravity_mps2, Vector3d::Zero());       // no sample: zero, not NaN
}

TEST(ImuRules, CommandInForceTimesOutAndNeedsTheMinimumSpeed) {
  ImuCollisionConfig c;  // timeout 1 s, min speed 0.2 m/s
  TimedValue received;
  received.set(10.0, -0.5);
  CommandInForce cmd = badgr_drivers::commandInForce(received, 11.0, c);  // 1.0 s old: in force
  EXPECT_DOUBLE_EQ(cmd.speed_mps, -0.5);
  EXPECT_EQ(cmd.dir, -1);
  cmd = badgr_drivers::commandInForce(received, 11.01, c);  // 1.01 s > 1 s: zero
  EXPECT_DOUBLE_EQ(cmd.speed_mps, 0.0);
  EXPECT_EQ(cmd.dir, 0);
  received.set(10.0, 0.19);
  cmd = badgr_drivers::commandInForce(received, 10.0, c);  // 0.19 < 0.2: creeping, not moving
  EXPECT_DOUBLE_EQ(cmd.speed_mps, 0.19);
  EXPECT_EQ(cmd.dir, 0);
  EXPECT_FALSE(received.set(11.0, std::nan("")));  // dropped: the 0.19 command stays
  EXPECT_DOUBLE_EQ(received.value, 0.19);
  EXPECT_EQ(badgr_drivers::commandInForce(TimedValue(), 0.0, c).dir, 0);  // none received
}

TEST(ImuRules, FlipRuleKeepsTheTiltInFreeFall) {
  ImuCollisionConfig c;  // flip above 60 deg
  double tilt = 0.0;
  // Gravity at 45 deg between +y and +z: acos(cos 45) = pi / 4 < pi / 3.
  EXPECT_FALSE(badgr_drivers::flipRule(Vector3d(0, kG / std::sqrt(2.0), kG / std::sqrt(2.0)), c, &tilt));
  EXPECT_NEAR(tilt, M_PI / 4, 1e-12);
  EXPECT_TRUE(badgr_drivers::flipRule(Vector3d(0, kG, 0), c, &tilt));  // on its side: pi / 2 > pi / 3
  EXPECT_NEAR(tilt, M_PI / 2, 1e-12);
  EXPECT_TRUE(badgr_drivers::flipRule(Vector3d(0, 0, 0.5), c, &tilt));  // |g| 0.5 <= 1: tilt kept
  EXPECT_NEAR(tilt, M_PI / 2, 1e-12);
}

TEST(ImuRules, StallRuleNeedsStallTime) {
  ImuCollisionConfig c;  // ratio 0.3, 0.7 s
  StallTimer timer;
  // Commanded 1 m/s, odometry 0.2 < 0.3 x 1: stalled from t = 0, reported once 0.7 s have passed.
  EXPECT_FALSE(badgr_drivers::stallRule(forward(1.0), true, 0.2, 0.0, c, &timer));
  EXPECT_FALSE(badgr_drivers::stallRule(forward(1.0), true, 0.2, 0.6875, c, &timer));  // 0.6875 < 0.7
  EXPECT_TRUE(badgr_drivers::stallRule(forward(1.0), true, 0.2, 0.75, c, &timer));
  EXPECT_FALSE(badgr_drivers::stallRule(forward(1.0), false, 0.2, 0.8, c, &timer));  // stale odometry
  EXPECT_FALSE(timer.running);
  EXPECT_FALSE(badgr_drivers::stallRule(forward(1.0), true, 0.3, 0.9, c, &timer));  // 0.3 is not < 0.3
  c.stall_speed_ratio = 0.0;                                                       // rule off
  EXPECT_FALSE(badgr_drivers::stallRule(forward(1.0), true, 0.0, 2.0, c, &timer));
}

TEST(ImuRules, QuietRuleWantsADropAfterAWholeWindow) {
  ImuCollisionConfig c = quietConfig(0.05, 0.3, 0.15);  // quiet |w| < 0.05, |a| < 0.3; moving before > 0.15
  ImuWindowStats w;
  w.quiet_samples = 3;
  w.gyro_quiet_radps = 0.01;
  w.accel_quiet_mps2 = 0.1;
  w.before_samples = 3;
  w.gyro_before_radps = 0.5;
  EXPECT_TRUE(badgr_drivers::quietRule(forward(1.0), 1.0, w, false, c));
  // the window before must be commanded too: turning in place (no linear command) then driving off on
  // smooth ground drops |w| without anything holding the robot
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 0.99, w, false, c));
  EXPECT_TRUE(badgr_drivers::quietRule(forward(1.0), 0.5, w, true, c));  // ... once stuck one window holds
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 0.49, w, true, c));  // commanded < one window
  EXPECT_FALSE(badgr_drivers::quietRule(CommandInForce(), 1.0, w, false, c));  // not commanded
  w.gyro_before_radps = 0.1;  // 0.1 <= 0.15: no drop ...
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 1.0, w, false, c));
  EXPECT_TRUE(badgr_drivers::quietRule(forward(1.0), 1.0, w, true, c));  // ... but already stuck: holds
  w.accel_quiet_mps2 = 0.3;  // 0.3 is not < 0.3
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 1.0, w, true, c));
  c.quiet_gyro_radps = 0.0;  // off
  w.accel_quiet_mps2 = 0.1;
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 1.0, w, true, c));
}

TEST(ImuRules, QuietRuleWithoutTheAccelerometer) {
  // quiet_accel_mps2 0: a robot pinned against a tree shakes from its spinning wheels (|a| as when driving),
  // but it no longer turns: the gyro alone decides.
  ImuCollisionConfig c = quietConfig(0.06, 0.0, 0.15);
  ImuWindowStats w;
  w.quiet_samples = w.before_samples = 3;
  w.gyro_quiet_radps = 0.03;  // the simulator's pinned robot: 0.023-0.043 rad/s
  w.accel_quiet_mps2 = 0.65;  // and 0.53-0.96 m/s^2
  w.gyro_before_radps = 0.3;
  EXPECT_TRUE(badgr_drivers::quietRule(forward(1.0), 1.0, w, false, c));
  w.gyro_quiet_radps = 0.06;  // 0.06 is not < 0.06
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 1.0, w, false, c));
  c.quiet_accel_mps2 = 0.3;  // read again: 0.65 is not quiet
  w.gyro_quiet_radps = 0.03;
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 1.0, w, false, c));
}

TEST(ImuRules, QuietRuleWithoutADrop) {
  // moving_gyro_radps 0: quiet over one whole commanded window is stuck, whatever came before.
  const ImuCollisionConfig c = quietConfig(0.06, 0.0, 0.0);
  EXPECT_EQ(c.validate(), "");
  ImuWindowStats w;
  w.quiet_samples = 3;
  w.gyro_quiet_radps = 0.03;
  w.before_samples = 0;  // nothing before (the window began with the command)
  EXPECT_TRUE(badgr_drivers::quietRule(forward(1.0), 0.5, w, false, c));
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 0.49, w, false, c));  // still commanded < one window
  w.quiet_samples = 2;  // too few samples to tell
  EXPECT_FALSE(badgr_drivers::quietRule(forward(1.0), 0.5, w, false, c));
}

TEST(ImuRules, ImpactRuleHoldsAndLatchesItsPeak) {
  ImuCollisionConfig c;  // drop > 0.3 m/s, held 1 s
  ImpactLatch latch;
  EXPECT_FALSE(badgr_drivers::impactRule(forward(1.0), 0.29, 5.0, 0.0, false, c, &latch));  // 0.29 < 0.3
  EXPECT_TRUE(badgr_drivers::impactRule(forward(1.0), 0.625, 40.0, 1.0, false, c, &latch));
  EXPECT_DOUBLE_EQ(latch.until_s, 2.0);  // 1.0 + 1 s hold
  EXPECT_TRUE(badgr_drivers::impactRule(forward(1.0), 0.1, 2.0, 2.0, false, c, &latch));  // 2.0 <= 2.0
  EXPECT_DOUBLE_EQ(latch.peak_mps2, 40.0);                                               // max(40, 2)
  EXPECT_DOUBLE_EQ(latch.drop_mps, 0.625);
  EXPECT_TRUE(badgr_drivers::impactRule(forward(1.0), 0.1, 1.0, 2.5, true, c, &latch));  // stuck: held on
  EXPECT_FALSE(badgr_drivers::impactRule(forward(1.0), 0.1, 1.0, 2.6, false, c, &latch));  // hold over
  EXPECT_FALSE(badgr_drivers::impactRule(forward(1.0), 0.1, 1.0, 2.7, true, c, &latch));  // never comes back
  // A new impact starts its own peak and drop; reversing the command ends it at once.
  EXPECT_TRUE(badgr_drivers::impactRule(forward(1.0), 0.4, 9.0, 3.0, false, c, &latch));
  EXPECT_DOUBLE_EQ(latch.peak_mps2, 9.0);
  EXPECT_DOUBLE_EQ(latch.drop_mps, 0.4);
  CommandInForce back;
  back.speed_mps = -0.5;
  back.dir = -1;
  EXPECT_FALSE(badgr_drivers::impactRule(back, -0.4, 9.0, 3.1, false, c, &latch));
  c.impact_speed_drop_mps = 0.0;  // rule off
  EXPECT_FALSE(badgr_drivers::impactRule(forward(1.0), 5.0, 50.0, 4.0, false, c, &latch));
}

TEST(ImuRules, EventKindOrder) {
  EXPECT_EQ(badgr_drivers::eventKind(true, true, true), ImuEventKind::FLIP);
  EXPECT_EQ(badgr_drivers::eventKind(false, true, true), ImuEventKind::IMPACT);
  EXPECT_EQ(badgr_drivers::eventKind(false, false, true), ImuEventKind::STUCK);
  EXPECT_EQ(badgr_drivers::eventKind(false, false, false), ImuEventKind::NONE);
}
