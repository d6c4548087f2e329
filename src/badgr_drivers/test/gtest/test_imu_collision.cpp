#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "badgr_drivers/core/imu_collision.hpp"
#include "test/gtest/expect_rejected.hpp"

using badgr_drivers::ImuCollision;
using badgr_drivers::ImuCollisionConfig;
using badgr_drivers::ImuEventKind;
using badgr_drivers::StampVerdict;
using Eigen::Vector3d;

namespace {
// 64 Hz: stamps k / 64 are exact in binary, so window boundaries are exact too.
const double kDt = 1.0 / 64.0;
const double kG = 9.81;

struct Feed {
  ImuCollision det;
  double t = 0.0;
  explicit Feed(const ImuCollisionConfig& c = ImuCollisionConfig()) : det(c) {}
  // n samples with the given specific force and angular velocity; gyro alternates sign (vibration).
  void imu(int n, const Vector3d& a, double gyro_radps) {
    for (int k = 0; k < n; ++k) {
      t += kDt;
      const double s = (k % 2 == 0) ? 1.0 : -1.0;
      det.addImu(t, a, Vector3d(s * gyro_radps, 0.0, 0.0));
    }
  }
  // Driving at a constant command and odometry speed, refreshing both every sample.
  void drive(int n, double cmd_mps, double odom_mps, double gyro_radps,
             const Vector3d& a = Vector3d(0, 0, kG)) {
    for (int k = 0; k < n; ++k) {
      det.addCommand(t, cmd_mps);
      det.addOdometry(t, odom_mps);
      imu(1, a, gyro_radps);
    }
  }
  // n samples (1 s by default) at 1 m/s on smooth ground: |w| 0.02 rad/s, command and odometry 1 m/s.
  void cruise(int n = 64) { drive(n, 1.0, 1.0, 0.02); }
  // n samples of a jolt of accel_x [m/s^2] along x, commanded cmd_mps (odometry the same; |w| 0.02 rad/s
  // while driving, 0 parked).
  void jolt(double accel_x, int n = 1, double cmd_mps = 1.0) {
    drive(n, cmd_mps, cmd_mps, cmd_mps == 0.0 ? 0.0 : 0.02, Vector3d(accel_x, 0, kG));
  }
};
}  // namespace

TEST(ImuCollision, LevelDrivingIsClear) {
  Feed f;
  f.drive(128, 1.0, 1.0, 0.02);  // 2 s at 1 m/s on smooth ground
  const auto& r = f.det.result();
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.kind, ImuEventKind::NONE);
  EXPECT_NEAR(r.tilt_rad, 0.0, 1e-9);
  EXPECT_NEAR(r.angular_speed_radps, 0.02, 1e-12);  // |w| = 0.02 on every sample
  EXPECT_DOUBLE_EQ(r.commanded_speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(r.body_speed_mps, 1.0);
  EXPECT_NEAR(r.linear_accel_mps2, 0.0, 1e-9);  // constant specific force minus its mean
}

TEST(ImuCollision, FlipOnItsSide) {
  Feed f;
  f.imu(64, Vector3d(0, 0, kG), 0.0);
  EXPECT_FALSE(f.det.result().flipped);
  // Gravity along +y: the robot lies on its side, tilt 90 deg > 60 deg. The 0.5 s mean crosses 60 deg once
  // most of the window is on the side; after a full window it is exactly 90 deg.
  f.imu(64, Vector3d(0, kG, 0), 0.0);
  const auto& r = f.det.result();
  EXPECT_TRUE(r.flipped);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.kind, ImuEventKind::FLIP);
  EXPECT_NEAR(r.tilt_rad, M_PI / 2.0, 1e-9);
}

TEST(ImuCollision, FortyFiveDegreeSlopeIsNotAFlip) {
  Feed f;
  f.imu(64, Vector3d(0, kG * std::sin(M_PI / 4), kG * std::cos(M_PI / 4)), 0.0);
  EXPECT_NEAR(f.det.result().tilt_rad, M_PI / 4, 1e-9);  // acos(cos 45 deg)
  EXPECT_FALSE(f.det.result().flipped);
}

TEST(ImuCollision, ImpactWhileDrivingForward) {
  Feed f;
  f.cruise();
  // One sample of -15 m/s^2 along x: speed lost = 15 / 64 = 0.23 m/s < 0.3 within the 0.1 s window.
  f.jolt(-15.0);
  EXPECT_FALSE(f.det.result().impact);
  EXPECT_NEAR(f.det.result().speed_drop_mps, 15.0 / 64.0, 1e-9);
  f.cruise();
  // One sample of -40 m/s^2 (the gravity estimate before it is exactly g, so the gravity-free x is -40):
  // 40 / 64 = 0.625 m/s lost > 0.3.
  f.jolt(-40.0);
  const double t_impact = f.t;
  auto r = f.det.result();
  EXPECT_TRUE(r.impact);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.kind, ImuEventKind::IMPACT);
  EXPECT_NEAR(r.speed_drop_mps, 0.625, 1e-9);
  EXPECT_NEAR(r.linear_accel_mps2, 40.0, 1e-9);  // peak gravity-free |a|
  // The drop stays above 0.3 while the spike is inside the 0.1 s window: the gravity estimate now holds
  // -40/31, so each later sample adds +40/31/64 = 0.0202 m/s back: 0.625, 0.605, ..., 0.504 at 6/64 s; at
  // 7/64 s the spike has left the window. Held impact_hold_s = 1 s after the last of them: on at
  // 69/64 = 1.078 s <= 6/64 + 1 = 1.094 s, off at 71/64 = 1.109 s.
  f.drive(69, 1.0, 1.0, 0.02);
  EXPECT_TRUE(f.det.result().impact);
  EXPECT_NEAR(f.det.result().linear_accel_mps2, 40.0, 1e-9);
  EXPECT_NEAR(f.t - t_impact, 69.0 / 64.0, 1e-12);
  f.drive(2, 1.0, 1.0, 0.02);
  EXPECT_FALSE(f.det.result().impact);
  EXPECT_FALSE(f.det.result().collision);
}

TEST(ImuCollision, ImpactEndsWhenTheCommandReverses) {
  Feed f;
  f.cruise();
  f.jolt(-40.0);
  EXPECT_TRUE(f.det.result().impact);
  f.drive(1, -0.5, 0.0, 0.02);  // the reset manoeuvre backs up
  EXPECT_FALSE(f.det.result().impact);
  f.drive(8, -0.5, -0.5, 0.02);  // 8 / 64 s: the spike has left the 0.1 s window
  f.drive(1, 1.0, 1.0, 0.02);    // and driving on does not bring the old impact back
  EXPECT_FALSE(f.det.result().impact);
}

TEST(ImuCollision, NoImpactWithoutCommandOrWhenAccelerating) {
  Feed f;
  f.drive(64, 0.0, 0.0, 0.0);
  f.jolt(-40.0, 1, 0.0);  // pushed while parked: not "commanded to move"
  EXPECT_FALSE(f.det.result().impact);
  f.drive(8, 0.0, 0.0, 0.0);  // the jolt leaves the 0.1 s window before the robot is commanded
  f.cruise();
  EXPECT_FALSE(f.det.result().impact);
  f.jolt(+40.0);  // a forward jolt is not a speed drop
  EXPECT_FALSE(f.det.result().impact);
  f.drive(64, -1.0, -1.0, 0.02);
  f.jolt(+40.0, 1, -1.0);  // reversing into something: +x deceleration
  EXPECT_TRUE(f.det.result().impact);
}

TEST(ImuCollision, ImpactIntegratesOverTheWindow) {
  Feed f;
  f.cruise();
  // Four samples of -6 m/s^2 in a row. The gravity estimate (mean of the 31 samples of the 0.5 s before)
  // follows them: gravity-free x = -6, -6 + 6/31, -6 + 12/31, -6 + 18/31; summed times 1/64 s:
  // (6 + 5.806 + 5.613 + 5.419) / 64 = 0.357 m/s > 0.3 (after three samples only 0.272).
  f.jolt(-6.0, 3);
  EXPECT_FALSE(f.det.result().impact);
  EXPECT_NEAR(f.det.result().speed_drop_mps, (18.0 - 18.0 / 31.0) / 64.0, 1e-9);
  f.jolt(-6.0);
  EXPECT_TRUE(f.det.result().impact);
  EXPECT_NEAR(f.det.result().speed_drop_mps, (24.0 - 36.0 / 31.0) / 64.0, 1e-9);
}

TEST(ImuCollision, QuietAfterMovingIsStuck) {
  Feed f;  // defaults: quiet |w| < 0.06 over 1 s (64 samples), after |w| > 0.15; the accelerometer not read
  f.drive(128, 1.0, 1.0, 0.5);  // grass: |w| = 0.5 rad/s
  // Pinned against a tree: wheels spin (odometry 1 m/s), the body shakes (|a - g| about 0.6 m/s^2 in the
  // sim), but it no longer turns: |w| 0.03 rad/s.
  const Vector3d shaking(0.6, 0.0, kG);
  f.drive(57, 1.0, 1.0, 0.03, shaking);
  // 7 grass samples left in the window: mean |w| = (7 * 0.5 + 57 * 0.03) / 64 = 0.0814 > 0.06
  EXPECT_FALSE(f.det.result().stuck_quiet);
  EXPECT_NEAR(f.det.result().angular_speed_radps, (7 * 0.5 + 57 * 0.03) / 64, 1e-12);
  f.drive(3, 1.0, 1.0, 0.03, shaking);
  // 4 grass samples left: (4 * 0.5 + 60 * 0.03) / 64 = 0.0594 < 0.06; the window before averaged 0.5
  EXPECT_TRUE(f.det.result().stuck_quiet);
  EXPECT_FALSE(f.det.result().stalled);  // odometry reads the spinning wheels as 1 m/s
  EXPECT_TRUE(f.det.result().collision);
  EXPECT_EQ(f.det.result().kind, ImuEventKind::STUCK);
  f.drive(256, 1.0, 1.0, 0.03, shaking);  // stays stuck while quiet and commanded
  EXPECT_TRUE(f.det.result().stuck_quiet);
  f.drive(1, 0.0, 0.0, 0.0);  // command stops: no longer "commanded to move"
  EXPECT_FALSE(f.det.result().stuck_quiet);
}

TEST(ImuCollision, SmoothGroundWithoutADropIsNotStuck) {
  Feed f;
  f.drive(256, 1.0, 1.0, 0.02);  // quiet all along, but never "moving" before: no drop
  EXPECT_FALSE(f.det.result().stuck_quiet);
  EXPECT_FALSE(f.det.result().collision);
}

TEST(ImuCollision, TurningInPlaceThenSmoothGroundIsNotStuck) {
  // test/bags/tall_grass.bag: turning in place at 1 rad/s (no linear command), then straight on concrete at
  // |w| 0.02: the |w| drops, but the window before was no drive.
  Feed f;
  f.drive(128, 0.0, 0.0, 1.0);
  for (int k = 0; k < 256; ++k) {
    f.drive(1, 1.0, 1.0, 0.02);
    ASSERT_FALSE(f.det.result().stuck_quiet) << "sample " << k;
  }
}

TEST(ImuCollision, QuietRuleOffAtZero) {
  ImuCollisionConfig c;
  c.quiet_gyro_radps = 0.0;
  Feed f(c);
  f.drive(128, 1.0, 1.0, 0.5);
  f.drive(128, 1.0, 1.0, 0.0);
  EXPECT_FALSE(f.det.result().stuck_quiet);
  EXPECT_FALSE(f.det.result().collision);
}

TEST(ImuCollision, QuietWithoutADropWhenMovingIsZero) {
  ImuCollisionConfig c;
  c.moving_gyro_radps = 0.0;  // no drop needed: quiet over one commanded window is stuck
  Feed f(c);
  f.drive(63, 1.0, 1.0, 0.02);
  EXPECT_FALSE(f.det.result().stuck_quiet);  // commanded for 63 / 64 of the window
  f.drive(2, 1.0, 1.0, 0.02);
  EXPECT_TRUE(f.det.result().stuck_quiet);
}

TEST(ImuCollision, OdometryStall) {
  Feed f;
  // Commanded 1 m/s, odometry 0.1 m/s < 0.3 x 1.0: stalled once it lasts 0.7 s.
  f.drive(1, 1.0, 0.1, 0.02);
  const double t0 = f.t;
  f.drive(43, 1.0, 0.1, 0.02);  // 43 / 64 = 0.672 s < 0.7
  EXPECT_FALSE(f.det.result().stalled);
  f.drive(2, 1.0, 0.1, 0.02);  // 45 / 64 = 0.703 s
  EXPECT_NEAR(f.t - t0, 45.0 / 64.0, 1e-12);
  EXPECT_TRUE(f.det.result().stalled);
  EXPECT_EQ(f.det.result().kind, ImuEventKind::STUCK);
  f.drive(1, 1.0, 0.5, 0.02);  // 0.5 >= 0.3: moving again
  EXPECT_FALSE(f.det.result().stalled);
}

TEST(ImuCollision, StaleOdometryOrCommandDisablesStall) {
  Feed f;
  f.det.addOdometry(0.0, 0.0);
  f.det.addCommand(0.0, 1.0);
  f.imu(96, Vector3d(0, 0, kG), 0.0);  // 1.5 s later: older than the 0.5 s odometry and 1 s command timeouts
  EXPECT_FALSE(f.det.result().stalled);
  EXPECT_TRUE(std::isnan(f.det.result().body_speed_mps));
  EXPECT_DOUBLE_EQ(f.det.result().commanded_speed_mps, 0.0);
}

TEST(ImuCollision, BadSamplesAreDroppedAndJumpBackResets) {
  Feed f;
  f.imu(128, Vector3d(0, kG, 0), 0.0);  // on its side, until t = 2 s
  EXPECT_TRUE(f.det.result().flipped);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f.det.addImu(f.t + kDt, Vector3d(nan, 0, 0), Vector3d::Zero()), StampVerdict::NOT_FINITE);
  EXPECT_EQ(f.det.addImu(nan, Vector3d(0, 0, kG), Vector3d::Zero()), StampVerdict::NOT_FINITE);
  EXPECT_EQ(f.det.addImu(f.t - 0.1, Vector3d(0, 0, kG), Vector3d::Zero()), StampVerdict::OUT_OF_ORDER);
  EXPECT_TRUE(f.det.result().flipped);  // dropped samples changed nothing
  EXPECT_FALSE(f.det.addCommand(f.t, nan));
  EXPECT_FALSE(f.det.addOdometry(f.t, std::numeric_limits<double>::infinity()));
  // The sim was reset: time restarts at 0.5 s (1.5 s back >= 1 s), robot upright. The old "on its side"
  // window is gone at once.
  EXPECT_EQ(f.det.addImu(0.5, Vector3d(0, 0, kG), Vector3d::Zero()), StampVerdict::JUMP_BACK);
  EXPECT_FALSE(f.det.result().flipped);
  EXPECT_NEAR(f.det.result().tilt_rad, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.det.result().stamp_s, 0.5);
}

TEST(ImuCollisionConfig, InvalidIsRejected) {
  using C = ImuCollisionConfig;
  expectRejected<ImuCollision>([](C& c) { c.quiet_window_s = 0.0; },
                               "quiet_window_s must be in [0.05, 10], got 0");
  // moving 0.01 below quiet 0.05: a "drop" upwards makes no sense
  expectRejected<ImuCollision>(
      [](C& c) {
        c.quiet_gyro_radps = 0.05;
        c.moving_gyro_radps = 0.01;
      },
      "moving_gyro_radps (0.01) must be 0 (no drop required) or >= quiet_gyro_radps (0.05): a drop goes from "
      "moving to quiet");
  expectRejected<ImuCollision>([](C& c) { c.stall_speed_ratio = 1.5; },
                               "stall_speed_ratio must be in [0, 1] (0 disables the stall rule), got 1.5");
  expectRejected<ImuCollision>([](C& c) { c.flip_tilt_rad = std::nan(""); },
                               "flip_tilt_rad must be in [0.1, pi], got nan");
  expectRejected<ImuCollision>(
      [](C& c) { c.impact_speed_drop_mps = -1.0; },
      "impact_speed_drop_mps must be in [0, 20] (0 disables the impact rule), got -1");
}
