#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "badgr_drivers/core/lidar_collision.hpp"
#include "test/gtest/expect_rejected.hpp"
#include "test/gtest/lidar_scans.hpp"

using badgr_drivers::footprintClearance;
using lidar_scans::Scan;

namespace {

// The arithmetic below assumes the laser at the footprint centre and a 0.25 m trip distance.
LidarCollisionConfig testConfig() {
  LidarCollisionConfig c;
  c.laser_offset_x_m = 0.0;
  c.trip_distance_m = 0.25;
  return c;
}

LidarCollisionResult run(const Scan& s, const LidarCollisionConfig& c = testConfig()) {
  return LidarCollision(c).process(s.view());
}
}  // namespace

TEST(FootprintClearance, OutsideInsideAndCorner) {
  // Jackal 0.508 x 0.430: half extents 0.254 x 0.215.
  EXPECT_NEAR(footprintClearance(1.0, 0.0, 0.508, 0.430), 0.746, 1e-12);   // 1.0 - 0.254
  EXPECT_NEAR(footprintClearance(0.0, -0.5, 0.508, 0.430), 0.285, 1e-12);  // 0.5 - 0.215
  EXPECT_NEAR(footprintClearance(0.354, 0.315, 0.508, 0.430), std::sqrt(0.02),
              1e-12);                                                      // corner: hypot(0.1, 0.1)
  EXPECT_NEAR(footprintClearance(0.0, 0.0, 0.508, 0.430), -0.215, 1e-12);  // centre: nearest edge is the side
  EXPECT_NEAR(footprintClearance(0.2, 0.0, 0.508, 0.430), -0.054, 1e-12);  // 0.2 - 0.254
}

TEST(LidarCollision, WallAheadTrips) {
  Scan s;
  // A wall 0.40 m ahead of the laser (at base_link origin), seen over +-10 beams: range = 0.4 / cos(bearing).
  s.wallAhead(0.4, 170, 190);
  const LidarCollisionResult r = run(s);
  ASSERT_TRUE(r.usable);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.hit_beams, 21);  // clearance 0.4 - 0.254 = 0.146 < 0.25 on all 21 beams
  EXPECT_EQ(r.largest_cluster_beams, 21);
  EXPECT_EQ(r.valid_beams, 21);
  EXPECT_EQ(r.no_return_beams, 339);
  EXPECT_NEAR(r.footprint_clearance_m, 0.146, 1e-5);
  EXPECT_GE(r.nearest_range_m, 0.4f - 1e-5f);
  EXPECT_LE(std::fabs(r.nearest_bearing_rad), 10.5 * s.increment);
}

TEST(LidarCollision, WallBeyondTripDistanceDoesNotTrip) {
  Scan s;
  // 0.55 m ahead: clearance 0.55 - 0.254 = 0.296 > 0.25.
  s.wallAhead(0.55, 170, 190);
  const LidarCollisionResult r = run(s);
  ASSERT_TRUE(r.usable);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.hit_beams, 0);
  EXPECT_NEAR(r.footprint_clearance_m, 0.296, 1e-5);
}

TEST(LidarCollision, OneNoisyBeamDoesNotTrip) {
  Scan s;
  s.ranges[100] = 0.3f;  // a single return inside the inflated footprint
  const LidarCollisionResult r = run(s);
  EXPECT_TRUE(r.usable);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.hit_beams, 1);
  EXPECT_EQ(r.largest_cluster_beams, 1);
  EXPECT_FLOAT_EQ(r.nearest_range_m, 0.3f);  // evidence is still reported
}

TEST(LidarCollision, TwoSeparateBeamsDoNotFormACluster) {
  Scan s;
  s.ranges[100] = 0.3f;
  s.ranges[103] = 0.3f;  // two non-hits in between > max_gap 1
  s.ranges[106] = 0.3f;
  EXPECT_FALSE(run(s).collision);
  EXPECT_EQ(run(s).largest_cluster_beams, 1);
}

TEST(LidarCollision, GapBridging) {
  Scan s;
  s.ranges[180] = 0.3f;
  s.ranges[181] = 0.3f;
  s.ranges[182] = kNan;  // a dropped beam inside a wall
  s.ranges[183] = 0.3f;
  LidarCollisionConfig c = testConfig();
  EXPECT_EQ(run(s, c).largest_cluster_beams, 3);  // 2 + 1 bridged over one gap
  EXPECT_TRUE(run(s, c).collision);
  c.max_gap_beams = 0;
  EXPECT_EQ(run(s, c).largest_cluster_beams, 2);
  EXPECT_FALSE(run(s, c).collision);
}

TEST(LidarCollision, ClusterWrapsAroundFullCircle) {
  Scan s;
  // Beams 358, 359, 0, 1 all look straight back (bearing ~ +-pi): 0.4 m behind, clearance 0.146.
  for (int i : {358, 359, 0, 1}) s.ranges[i] = 0.4f;
  const LidarCollisionResult r = run(s);
  EXPECT_EQ(r.hit_beams, 4);
  EXPECT_EQ(r.largest_cluster_beams, 4);
  EXPECT_TRUE(r.collision);
}

TEST(LidarCollision, PartialScanDoesNotWrap) {
  Scan s;
  s.ranges.assign(181, kInf);  // 180 deg front scan from -pi/2 to +pi/2
  s.angle_min = -M_PI / 2.0;
  s.increment = M_PI / 180.0;
  s.ranges[0] = s.ranges[1] = 0.3f;      // right side: x ~ 0, |y| = 0.3, clearance 0.085
  s.ranges[179] = s.ranges[180] = 0.3f;  // left side
  const LidarCollisionResult r = run(s);
  EXPECT_EQ(r.hit_beams, 4);
  EXPECT_EQ(r.largest_cluster_beams, 2);  // the ends are 180 deg apart, not neighbours
  EXPECT_FALSE(r.collision);
}

TEST(LidarCollision, LaserOffsetAndYaw) {
  Scan s;
  LidarCollisionConfig c = testConfig();
  c.laser_offset_x_m = 0.2;  // laser 0.2 m ahead of the footprint centre
  for (int i = 179; i <= 181; ++i) s.ranges[i] = 0.2f;
  // point x = 0.2 + 0.2 = 0.4: clearance 0.146 -> hit
  EXPECT_TRUE(run(s, c).collision);
  for (int i = 179; i <= 181; ++i) s.ranges[i] = 0.35f;
  // x = 0.55: clearance 0.296 -> no hit
  EXPECT_FALSE(run(s, c).collision);

  c.laser_offset_x_m = 0.0;
  c.laser_yaw_rad = M_PI;  // mounted backwards: bearing 0 looks along -x
  for (int i = 179; i <= 181; ++i) s.ranges[i] = 0.4f;
  const LidarCollisionResult r = run(s, c);
  EXPECT_TRUE(r.collision);
  EXPECT_NEAR(r.footprint_clearance_m, 0.146, 2e-3);  // |x| = 0.4 cos(<=1 deg) - 0.254
}

TEST(LidarCollision, ReturnInsideFootprintIsAHit) {
  Scan s;
  for (int i = 179; i <= 181; ++i) s.ranges[i] = 0.1f;
  const LidarCollisionResult r = run(s);
  EXPECT_TRUE(r.collision);
  EXPECT_LT(r.footprint_clearance_m, 0.0f);  // 0.1 - 0.254 = -0.154
  EXPECT_NEAR(r.footprint_clearance_m, -0.154, 1e-3);
}

TEST(LidarCollision, SpecialValuesAreIgnoredAndFlagged) {
  Scan s;
  s.ranges[10] = kNan;
  s.ranges[11] = -kInf;
  s.ranges[12] = -kInf;
  s.ranges[13] = -kInf;  // three "too close" beams must not trip on their own
  s.ranges[20] = 0.0f;
  s.ranges[21] = 0.0f;
  s.ranges[22] = 0.0f;
  s.ranges[30] = 0.01f;  // below range_min 0.05
  s.ranges[31] = 0.01f;
  s.ranges[32] = 0.01f;
  s.ranges[40] = 12.0f;  // == range_max: no return
  s.ranges[41] = 50.0f;
  const LidarCollisionResult r = run(s);
  EXPECT_TRUE(r.usable);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.valid_beams, 0);
  EXPECT_EQ(r.hit_beams, 0);
  EXPECT_EQ(r.no_return_beams, 360 - 10);
  using namespace badgr_drivers;  // NOLINT(build/namespaces)
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_NAN);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_NEG_INF);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_ZERO);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_BELOW_MIN);
  EXPECT_TRUE(std::isnan(r.nearest_range_m));
  EXPECT_TRUE(std::isnan(r.footprint_clearance_m));
}

TEST(LidarCollision, OpenSpaceIsUsableAndClear) {
  const LidarCollisionResult r = run(Scan());
  EXPECT_TRUE(r.usable);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.issues, 0u);
  EXPECT_EQ(r.no_return_beams, 360);
}

TEST(LidarCollision, UnusableScans) {
  using namespace badgr_drivers;  // NOLINT(build/namespaces)
  Scan empty;
  empty.ranges.clear();
  LidarCollisionResult r = run(empty);
  EXPECT_FALSE(r.usable);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_EMPTY);

  Scan zero_inc;
  zero_inc.increment = 0.0;
  r = run(zero_inc);
  EXPECT_FALSE(r.usable);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_BAD_GEOMETRY);

  Scan nan_inc;
  nan_inc.increment = std::nan("");
  EXPECT_FALSE(run(nan_inc).usable);

  Scan inverted;
  inverted.range_min = 5.0;
  inverted.range_max = 1.0;
  EXPECT_FALSE(run(inverted).usable);

  Scan all_nan;
  all_nan.ranges.assign(360, kNan);
  r = run(all_nan);
  EXPECT_FALSE(r.usable);
  EXPECT_TRUE(r.issues & LIDAR_ISSUE_NO_VALID_BEAM);
}

TEST(LidarCollision, NegativeIncrementScan) {
  Scan s;
  s.angle_min = M_PI;
  s.increment = -2.0 * M_PI / 360.0;             // clockwise scan: still a ring
  for (int i : {359, 0, 1}) s.ranges[i] = 0.4f;  // behind
  EXPECT_TRUE(run(s).collision);
}

TEST(LidarCollisionConfig, DefaultsAreTheDocumentedOnes) {
  const LidarCollisionConfig c;
  EXPECT_DOUBLE_EQ(c.laser_offset_x_m, 0.12);
  EXPECT_DOUBLE_EQ(c.trip_distance_m, 0.2);
  // Default geometry: a wall 0.30 m ahead of the laser is 0.42 m ahead of base_link: clearance 0.166 < 0.2.
  Scan s;
  s.wallAhead(0.30, 178, 182);
  const LidarCollisionResult r = LidarCollision(c).process(s.view());
  EXPECT_TRUE(r.collision);
  EXPECT_NEAR(r.footprint_clearance_m, 0.166, 1e-5);
  // 0.35 m ahead of the laser: clearance 0.216 > 0.2.
  s.wallAhead(0.35, 178, 182);
  EXPECT_FALSE(LidarCollision(c).process(s.view()).collision);
}

TEST(LidarCollisionConfig, InvalidIsRejected) {
  using C = LidarCollisionConfig;
  expectRejected<LidarCollision>([](C& c) { c.trip_distance_m = -0.1; },
                                 "trip_distance_m must be in [0, 5], got -0.1");
  expectRejected<LidarCollision>([](C& c) { c.min_cluster_beams = 0; },
                                 "min_cluster_beams must be in [1, 10000], got 0");
  expectRejected<LidarCollision>([](C& c) { c.footprint_length_m = std::nan(""); },
                                 "footprint_length_m must be in (0, 10], got nan");
  expectRejected<LidarCollision>([](C& c) { c.max_gap_beams = -1; },
                                 "max_gap_beams must be in [0, 100], got -1");
  expectRejected<LidarCollision>([](C& c) { c.laser_offset_y_m = 10.5; },
                                 "laser_offset_y_m must be finite and within 10 m, got 10.5");
  LidarCollision ok{LidarCollisionConfig()};
  LidarCollisionConfig c;
  c.footprint_width_m = 0.0;
  EXPECT_THROW(ok.setConfig(c), std::invalid_argument);
  EXPECT_DOUBLE_EQ(ok.config().footprint_width_m, 0.430);  // unchanged after a rejected update
}
