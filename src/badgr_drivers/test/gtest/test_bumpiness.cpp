#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "badgr_drivers/core/bumpiness.hpp"
#include "test/gtest/expect_rejected.hpp"

using badgr_drivers::Bumpiness;
using badgr_drivers::BumpinessConfig;
using badgr_drivers::StampVerdict;

namespace {
const double kDt = 1.0 / 64.0;  // exact binary stamps: a 0.25 s window holds exactly 16 samples

// The arithmetic below uses a 0.25 s window and a 0.2 rad/s threshold.
BumpinessConfig testConfig() {
  BumpinessConfig c;
  c.window_s = 0.25;
  c.threshold_radps = 0.2;
  return c;
}
}  // namespace

TEST(BumpinessConfig, DefaultsAreTheDocumentedOnes) {
  const BumpinessConfig c;
  EXPECT_DOUBLE_EQ(c.window_s, 0.5);
  EXPECT_DOUBLE_EQ(c.threshold_radps, 0.1);
  Bumpiness b{c};
  for (int k = 1; k <= 64; ++k) b.addSample(k * kDt, 0.054, 0.072);  // |(0.054, 0.072)| = 0.09 < 0.1
  EXPECT_EQ(b.result().samples, 32u);                                // t in (0.5, 1]: 32 samples
  EXPECT_FALSE(b.result().bumpy);
  b.addSample(65 * kDt, 0.6, 0.8);  // one sample of 1.0: mean (31 * 0.09 + 1.0) / 32 = 0.1184 > 0.1
  EXPECT_NEAR(b.result().angular_speed_radps, (31 * 0.09 + 1.0) / 32, 1e-12);
  EXPECT_TRUE(b.result().bumpy);
}

TEST(Bumpiness, MeanOfRollPitchRateMagnitude) {
  Bumpiness b{testConfig()};
  for (int k = 1; k <= 64; ++k) b.addSample(k * kDt, 0.3, -0.4);  // |(0.3, -0.4)| = 0.5
  const auto r = b.result();
  EXPECT_EQ(r.samples, 16u);  // t in (1 - 0.25, 1]: 16 samples at 64 Hz
  EXPECT_NEAR(r.angular_speed_radps, 0.5, 1e-12);
  EXPECT_TRUE(r.bumpy);  // 0.5 > 0.2
  EXPECT_DOUBLE_EQ(r.newest_stamp_s, 1.0);
}

TEST(Bumpiness, WindowSlides) {
  Bumpiness b{testConfig()};
  int k = 0;
  for (int i = 0; i < 16; ++i) b.addSample(++k * kDt, 0.1, 0.0);
  EXPECT_NEAR(b.result().angular_speed_radps, 0.1, 1e-12);
  EXPECT_FALSE(b.result().bumpy);
  for (int i = 0; i < 6; ++i) b.addSample(++k * kDt, 0.5, 0.0);
  // 10 samples of 0.1 and 6 of 0.5 in the window: (1.0 + 3.0) / 16 = 0.25 > 0.2
  EXPECT_NEAR(b.result().angular_speed_radps, 0.25, 1e-12);
  EXPECT_TRUE(b.result().bumpy);
}

TEST(Bumpiness, YawRateIsIgnored) {
  Bumpiness b{testConfig()};
  // Turning in place on flat ground: large yaw rate, no roll/pitch: the core only takes wx, wy.
  for (int k = 1; k <= 32; ++k) b.addSample(k * kDt, 0.0, 0.0);
  EXPECT_FALSE(b.result().bumpy);
  EXPECT_DOUBLE_EQ(b.result().angular_speed_radps, 0.0);
}

TEST(Bumpiness, TooFewSamplesAreNotBumpy) {
  Bumpiness b{testConfig()};
  for (int k = 1; k <= 4; ++k) b.addSample(k * kDt, 1.0, 0.0);  // 4 < min_samples 5
  EXPECT_EQ(b.result().samples, 4u);
  EXPECT_FALSE(b.result().bumpy);
  b.addSample(5 * kDt, 1.0, 0.0);
  EXPECT_TRUE(b.result().bumpy);
}

TEST(Bumpiness, GapEmptiesTheWindow) {
  Bumpiness b{testConfig()};
  for (int k = 1; k <= 16; ++k) b.addSample(k * kDt, 1.0, 0.0);
  b.addSample(10.0, 0.0, 0.0);  // 9.75 s later: the old samples left the window
  EXPECT_EQ(b.result().samples, 1u);
  EXPECT_FALSE(b.result().bumpy);
}

TEST(Bumpiness, BadSamples) {
  Bumpiness b{testConfig()};
  EXPECT_EQ(b.result().samples, 0u);
  EXPECT_FALSE(b.result().bumpy);
  for (int k = 1; k <= 16; ++k) b.addSample(k * kDt + 5.0, 1.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.addSample(6.0, nan, 0.0), StampVerdict::NOT_FINITE);
  EXPECT_EQ(b.addSample(nan, 0.0, 0.0), StampVerdict::NOT_FINITE);
  EXPECT_EQ(b.addSample(5.1, 0.0, 0.0), StampVerdict::OUT_OF_ORDER);  // older than 5.25, by < 1 s
  EXPECT_EQ(b.result().samples, 16u);
  EXPECT_TRUE(b.result().bumpy);
  // Clock jumped back by 5 s (sim reset): window cleared, the new sample is the only one.
  EXPECT_EQ(b.addSample(0.25, 0.0, 0.0), StampVerdict::JUMP_BACK);
  EXPECT_EQ(b.result().samples, 1u);
  EXPECT_FALSE(b.result().bumpy);
  EXPECT_EQ(b.addSample(0.25 + kDt, 0.0, 0.0), StampVerdict::ACCEPT);
}

TEST(BumpinessConfig, InvalidIsRejected) {
  using C = BumpinessConfig;
  expectRejected<Bumpiness>([](C& c) { c.window_s = 0.0; }, "window_s must be in (0, 60], got 0");
  expectRejected<Bumpiness>([](C& c) { c.threshold_radps = -0.1; },
                            "threshold_radps must be in [0, 50], got -0.1");
  expectRejected<Bumpiness>([](C& c) { c.min_samples = 0; }, "min_samples must be in [1, 100000], got 0");
  expectRejected<Bumpiness>([](C& c) { c.window_s = std::nan(""); }, "window_s must be in (0, 60], got nan");
}
