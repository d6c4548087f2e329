// The detectors' decimation: the publish grid on sample time and the most severe IMU state per message.
#include <gtest/gtest.h>

#include <vector>

#include "badgr_drivers/core/publish_grid.hpp"

namespace badgr_drivers {
namespace {

TEST(PublishGrid, DueOnTheFirstSampleAndAtEachBoundaryOfSampleTime) {
  PublishGrid g(20.0);
  // 100 Hz samples from 12.337 s: due at 12.337 (first), then at the first sample >= 12.35, 12.40, ...
  std::vector<double> due;
  for (int i = 0; i < 100; ++i) {
    const double t = 12.337 + 0.01 * i;
    if (g.due(t)) due.push_back(t);
  }
  ASSERT_EQ(due.size(), 21u);  // 12.337, then the 20 boundaries 12.35 .. 13.30 reached by 13.327
  EXPECT_DOUBLE_EQ(due[0], 12.337);
  EXPECT_NEAR(due[1], 12.357, 1e-9);
  EXPECT_NEAR(due[2], 12.407, 1e-9);
  EXPECT_NEAR(due.back(), 13.307, 1e-9);
}

TEST(PublishGrid, SlowerInputPublishesEverySampleAndResetRestarts) {
  PublishGrid g(16.0);                                          // period 0.0625 s (exact in binary)
  for (int i = 0; i <= 8; ++i) EXPECT_TRUE(g.due(0.125 * i));   // 8 Hz input: every sample is due
  EXPECT_FALSE(g.due(1.05));                                    // after 1.0 the next boundary is 1.0625
  EXPECT_TRUE(g.due(1.0625));
  g.reset();                                                    // clock jumped back
  EXPECT_TRUE(g.due(0.5));
  EXPECT_FALSE(g.due(0.55));                                    // next boundary 0.5625
}

ImuCollisionResult state(double t, bool collision, ImuEventKind kind) {
  ImuCollisionResult r;
  r.valid = true;
  r.stamp_s = t;
  r.collision = collision;
  r.kind = kind;
  return r;
}

TEST(SeverestSince, AShortImpactIsCarriedByTheNextMessage) {
  SeverestSince s;
  s.offer(state(1.00, false, ImuEventKind::NONE));
  s.offer(state(1.01, true, ImuEventKind::IMPACT));  // held for one sample only
  const ImuCollisionResult last = state(1.02, false, ImuEventKind::NONE);
  s.offer(last);
  const ImuCollisionResult out = s.take(last);
  EXPECT_TRUE(out.collision);
  EXPECT_EQ(out.kind, ImuEventKind::IMPACT);
  EXPECT_DOUBLE_EQ(out.stamp_s, 1.02);  // dated by the newest sample
  // the next period starts clean
  const ImuCollisionResult quiet = state(1.07, false, ImuEventKind::NONE);
  s.offer(quiet);
  EXPECT_FALSE(s.take(quiet).collision);
}

TEST(SeverestSince, TheHigherKindWinsAndTheFirstOfEqualKindsStays) {
  SeverestSince s;
  ImuCollisionResult impact = state(2.00, true, ImuEventKind::IMPACT);
  impact.linear_accel_mps2 = 30.0;
  s.offer(impact);
  ImuCollisionResult impact2 = state(2.01, true, ImuEventKind::IMPACT);
  impact2.linear_accel_mps2 = 5.0;
  s.offer(impact2);
  ImuCollisionResult out = s.take(impact2);
  EXPECT_EQ(out.kind, ImuEventKind::IMPACT);
  EXPECT_DOUBLE_EQ(out.linear_accel_mps2, 30.0);  // the first of equal kinds
  s.offer(state(3.00, true, ImuEventKind::IMPACT));
  s.offer(state(3.01, true, ImuEventKind::FLIP));
  const ImuCollisionResult stuck = state(3.02, true, ImuEventKind::STUCK);
  s.offer(stuck);
  EXPECT_EQ(s.take(stuck).kind, ImuEventKind::FLIP);  // impact < stuck < flip
}

}  // namespace
}  // namespace badgr_drivers
