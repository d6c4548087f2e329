#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "badgr_drivers/core/bumpiness.hpp"
#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/core/imu_frame.hpp"

using badgr_drivers::Bumpiness;
using badgr_drivers::BumpinessConfig;
using badgr_drivers::GravityCheck;
using badgr_drivers::GravityCheckConfig;
using badgr_drivers::ImuCollision;
using badgr_drivers::ImuCollisionConfig;
using badgr_drivers::ImuConditioner;
using badgr_drivers::ImuEventKind;
using badgr_drivers::ImuMounting;
using badgr_drivers::ImuSample;
using Eigen::Vector3d;

namespace {
const double kG = 9.81;
const double kHalfPi = M_PI / 2.0;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Feeds 1.5 s of a constant raw sample at 100 Hz; returns the conditioner.
ImuConditioner feed(const ImuMounting& m, const Vector3d& raw_accel, std::size_t* released = nullptr) {
  ImuConditioner c(m, GravityCheckConfig());
  std::size_t n = 0;
  for (int k = 0; k <= 150; ++k) n += c.add(10.0 + 0.01 * k, raw_accel, Vector3d(0.1, 0.0, 0.0)).size();
  if (released) *released = n;
  return c;
}
}  // namespace

TEST(ImuMounting, RollPitchYawMapAxesOntoBaseLink) {
  // roll +90 deg about x: the IMU's +y is base_link's +z (an IMU on its side, gravity on +y)
  const ImuMounting side = ImuMounting::fromRpy(kHalfPi, 0.0, 0.0);
  EXPECT_TRUE(side.accel(Vector3d(0, kG, 0)).isApprox(Vector3d(0, 0, kG), 1e-9));
  // roll 180 deg: upside down, z and y flip, x stays
  const ImuMounting flipped = ImuMounting::fromRpy(M_PI, 0.0, 0.0);
  EXPECT_TRUE(flipped.accel(Vector3d(1, 2, -kG)).isApprox(Vector3d(1, -2, kG), 1e-9));
  EXPECT_TRUE(flipped.gyro(Vector3d(0.3, 0.4, 0.5)).isApprox(Vector3d(0.3, -0.4, -0.5), 1e-9));
  // pitch -90 deg: the IMU's +x points up
  const Vector3d up = ImuMounting::fromRpy(0.0, -kHalfPi, 0.0).accel(Vector3d(kG, 0, 0));
  EXPECT_TRUE(up.isApprox(Vector3d(0, 0, kG), 1e-9));
  // yaw 90 deg: IMU x = base y
  const Vector3d left = ImuMounting::fromRpy(0.0, 0.0, kHalfPi).gyro(Vector3d(1, 0, 0));
  EXPECT_TRUE(left.isApprox(Vector3d(0, 1, 0), 1e-9));
  // units: 1.03 g -> 1.03 * 9.80665 = 10.10 m/s^2
  const ImuMounting g = ImuMounting::fromRpy(0, 0, 0, badgr_drivers::kStandardGravity);
  EXPECT_NEAR(g.accel(Vector3d(0, 0, 1.03)).z(), 10.1008, 1e-4);
  EXPECT_EQ(g.validate(), "");
  ImuMounting bad;
  bad.rotation(0, 0) = 2.0;
  EXPECT_NE(bad.validate(), "");
}

TEST(GravityCheck, UprightPassesAndReleasesEverySample) {
  std::size_t released = 0;
  ImuConditioner c = feed(ImuMounting(), Vector3d(0.1, -0.1, kG), &released);
  EXPECT_EQ(c.verdict(), GravityCheck::Verdict::OK);
  EXPECT_EQ(released, 151u);  // the held-back first second comes out when the check passes: nothing lost
}

TEST(GravityCheck, GravityOnPlusYIsRefusedWithTheSettingToChange) {
  std::size_t released = 0;
  ImuConditioner c = feed(ImuMounting(), Vector3d(0.0, kG, 0.0), &released);
  ASSERT_EQ(c.verdict(), GravityCheck::Verdict::FAILED);
  EXPECT_EQ(released, 0u);  // nothing labelled
  const std::string& m = c.message();
  EXPECT_TRUE(contains(m, "(0.00, 9.81, 0.00)")) << m;     // what was measured
  EXPECT_TRUE(contains(m, "+y of the IMU frame")) << m;     // where gravity is
  EXPECT_TRUE(contains(m, "imu/mounting_rpy_rad")) << m;    // which setting
  EXPECT_TRUE(contains(m, "[1.5708, 0, 0]")) << m;          // and to what
  // The suggested mounting passes.
  EXPECT_EQ(feed(ImuMounting::fromRpy(kHalfPi, 0, 0), Vector3d(0.0, kG, 0.0)).verdict(),
            GravityCheck::Verdict::OK);
}

TEST(GravityCheck, UpsideDownIsRefusedUnlessTheMountingSaysSo) {
  ImuConditioner c = feed(ImuMounting(), Vector3d(0.0, 0.0, -kG));
  ASSERT_EQ(c.verdict(), GravityCheck::Verdict::FAILED);
  EXPECT_TRUE(contains(c.message(), "upside down")) << c.message();
  EXPECT_TRUE(contains(c.message(), "[3.14159, 0, 0]")) << c.message();
  EXPECT_EQ(feed(ImuMounting::fromRpy(M_PI, 0, 0), Vector3d(0.0, 0.0, -kG)).verdict(),
            GravityCheck::Verdict::OK);
}

TEST(GravityCheck, AccelerationInGIsRefusedUnlessTheUnitsSaySo) {
  ImuConditioner c = feed(ImuMounting(), Vector3d(0.0, 0.0, 1.03));
  ASSERT_EQ(c.verdict(), GravityCheck::Verdict::FAILED);
  EXPECT_TRUE(contains(c.message(), "imu/accel_units: g")) << c.message();
  EXPECT_TRUE(contains(c.message(), "|a| = 1.03")) << c.message();
  const ImuMounting g = ImuMounting::fromRpy(0, 0, 0, badgr_drivers::kStandardGravity);
  // 1.03 g = 10.10 m/s^2: within 20 %
  EXPECT_EQ(feed(g, Vector3d(0.0, 0.0, 1.03)).verdict(), GravityCheck::Verdict::OK);
  // units g on an IMU that reports m/s^2: 9.81 g = 96 m/s^2
  ImuConditioner wrong = feed(g, Vector3d(0.0, 0.0, kG));
  EXPECT_EQ(wrong.verdict(), GravityCheck::Verdict::FAILED);
  EXPECT_TRUE(contains(wrong.message(), "imu/accel_units: mps2")) << wrong.message();
}

TEST(GravityCheck, SlopeWithinTheToleranceAndDisabledCheckPass) {
  // 30 deg slope: (sin 30, 0, cos 30) * 9.81; max tilt 0.6 rad = 34 deg
  EXPECT_EQ(feed(ImuMounting(), Vector3d(0.5 * kG, 0, 0.866 * kG)).verdict(), GravityCheck::Verdict::OK);
  GravityCheckConfig off;
  off.window_s = 0.0;
  ImuConditioner c(ImuMounting(), off);
  EXPECT_EQ(c.add(1.0, Vector3d(0, kG, 0), Vector3d::Zero()).size(), 1u);  // off: passes through at once
  GravityCheckConfig bad;
  bad.window_s = -1.0;
  EXPECT_THROW(ImuConditioner(ImuMounting(), bad), std::invalid_argument);
}

TEST(ImuCollision, UpsideDownImuLabelsLikeAnUprightOneOnceMounted) {
  // An upside-down IMU fed raw would be a FLIP for the whole run (tilt 180 deg); through its mounting the
  // same run is level driving: no event.
  ImuCollision raw{ImuCollisionConfig()};
  ImuCollision mounted{ImuCollisionConfig()};
  const ImuMounting m = ImuMounting::fromRpy(M_PI, 0, 0);
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k;
    const Vector3d a(0.0, 0.0, -kG), w(0.02, -0.01, 0.0);
    raw.addImu(t, a, w);
    mounted.addImu(t, m.accel(a), m.gyro(w));
  }
  EXPECT_EQ(raw.result().kind, ImuEventKind::FLIP);
  EXPECT_EQ(mounted.result().kind, ImuEventKind::NONE);
}

TEST(ImuCollision, ImpactWindowIsSizedByTimeAtASlowImu) {
  // 8 Hz IMU (0.125 s apart): a 0.1 s impact window would hold one sample and the integration step would be
  // capped at 0.05 s. Sized by time: the window is 2 x 0.125 = 0.25 s and the step 0.125 s.
  ImuCollision d{ImuCollisionConfig()};
  const double dt = 0.125;
  int k = 0;
  for (; k < 16; ++k) {
    d.addCommand(k * dt, 1.0);
    d.addImu(k * dt, Vector3d(0, 0, kG), Vector3d::Zero());
  }
  EXPECT_NEAR(d.result().rate_hz, 8.0, 1e-9);
  EXPECT_NEAR(d.result().impact_window_s, 0.25, 1e-9);
  EXPECT_FALSE(d.result().impact);
  // One sample of -6 m/s^2 along x (gravity estimate still (0, 0, 9.81)): 6 * 0.125 = 0.75 m/s lost > 0.5
  d.addCommand(k * dt, 1.0);
  d.addImu(k * dt, Vector3d(-6.0, 0, kG), Vector3d::Zero());
  EXPECT_TRUE(d.result().impact);
  EXPECT_EQ(d.result().kind, ImuEventKind::IMPACT);
}

TEST(Bumpiness, SlowImuStillLabelsWithWindowsSizedByTime) {
  // 8 Hz (period 0.125 s, exact in binary): a 0.5 s window holds 0.5 / 0.125 = 4 samples < min_samples 5.
  // The old rule forced every window to not bumpy; sized by time, 4 samples are required and it labels.
  BumpinessConfig c;  // window 0.5 s, threshold 0.1 rad/s, min_samples 5
  Bumpiness b{c};
  for (int k = 0; k < 20; ++k) b.addSample(0.125 * k, 0.3, 0.4);  // |(0.3, 0.4)| = 0.5 > 0.1
  const auto r = b.result();
  EXPECT_EQ(r.samples, 4u);  // t in (2.375 - 0.5, 2.375]: 2.0, 2.125, 2.25, 2.375
  EXPECT_EQ(r.required_samples, 4u);
  EXPECT_TRUE(r.rate_limited);
  EXPECT_NEAR(r.rate_hz, 8.0, 1e-9);
  EXPECT_TRUE(r.bumpy);
  // At 100 Hz nothing changes: 50 samples fit, min_samples 5 applies.
  Bumpiness f{c};
  for (int k = 0; k < 100; ++k) f.addSample(0.01 * k, 0.3, 0.4);
  EXPECT_FALSE(f.result().rate_limited);
  EXPECT_EQ(f.result().required_samples, 5u);
}
