// The cached-geometry path of LidarCollision against the straightforward reference: same results, field by
// field, on random scans (special range values included) whose geometry changes mid-stream.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "badgr_drivers/core/lidar_collision.hpp"
#include "test/gtest/lidar_scans.hpp"

using badgr_drivers::lidarCollisionReference;

namespace {
// The simulator's ring geometry over ranges.
LidarScanView ringScan(const std::vector<float>& ranges) {
  lidar_scans::Scan s;
  LidarScanView v = s.view();
  v.ranges = ranges.data();
  v.size = ranges.size();
  return v;
}

// Equal, or both NaN (a NaN field means "no such return" in both).
bool same(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

::testing::AssertionResult sameResult(const LidarCollisionResult& a, const LidarCollisionResult& b) {
  if (a.usable == b.usable && a.collision == b.collision && a.issues == b.issues &&
      same(a.nearest_range_m, b.nearest_range_m) && same(a.nearest_bearing_rad, b.nearest_bearing_rad) &&
      same(a.footprint_clearance_m, b.footprint_clearance_m) && a.valid_beams == b.valid_beams &&
      a.no_return_beams == b.no_return_beams && a.hit_beams == b.hit_beams &&
      a.largest_cluster_beams == b.largest_cluster_beams)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "cached: usable " << a.usable << " collision " << a.collision << " issues " << a.issues
         << " nearest " << a.nearest_range_m << " @ " << a.nearest_bearing_rad << " clearance "
         << a.footprint_clearance_m << " valid " << a.valid_beams << " no_return " << a.no_return_beams
         << " hits " << a.hit_beams << " largest " << a.largest_cluster_beams << "; reference: usable "
         << b.usable << " collision " << b.collision << " issues " << b.issues << " nearest "
         << b.nearest_range_m << " @ " << b.nearest_bearing_rad << " clearance " << b.footprint_clearance_m
         << " valid " << b.valid_beams << " no_return " << b.no_return_beams << " hits " << b.hit_beams
         << " largest " << b.largest_cluster_beams;
}

struct Geometry {
  double angle_min;
  double increment;
  std::size_t size;
};

// Full circles (both directions, 1 and 0.5 degrees, a ring that is half a beam short), partial scans, and
// tiny ones.
const std::vector<Geometry>& geometries() {
  static const std::vector<Geometry> g = {
      {-M_PI, 2.0 * M_PI / 360.0, 360},  {M_PI, -2.0 * M_PI / 360.0, 360},
      {-M_PI, 2.0 * M_PI / 720.0, 720},  {0.3, 2.0 * M_PI / 360.0, 360},
      {-M_PI, 2.0 * M_PI / 359.5, 359},  {-M_PI / 2.0, M_PI / 180.0, 181},
      {-2.356, 0.004363, 1081},          {1.0, -0.01, 50},
      {0.0, 0.1, 1},                     {-0.1, 0.1, 3},
  };
  return g;
}

// Clusters of near returns on a far or empty background, sprinkled with every special value.
std::vector<float> randomRanges(std::mt19937* rng, std::size_t n, double range_min, double range_max) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> r(n);
  float near = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    if (u(*rng) < 0.08f) near = near > 0.0f ? 0.0f : 0.05f + 0.6f * u(*rng);  // start / end a cluster
    const float p = u(*rng);
    if (p < 0.04f)
      r[i] = kNan;
    else if (p < 0.07f)
      r[i] = kInf;
    else if (p < 0.09f)
      r[i] = -kInf;
    else if (p < 0.10f)
      r[i] = (p < 0.095f) ? 0.0f : -1.0f;
    else if (p < 0.12f)
      r[i] = static_cast<float>(range_min * u(*rng));  // below range_min
    else if (p < 0.13f)
      r[i] = static_cast<float>(range_max);  // == range_max: no return
    else if (near > 0.0f)
      r[i] = near + 0.05f * u(*rng);
    else
      r[i] = 0.3f + 15.0f * u(*rng);  // some beyond range_max
  }
  return r;
}
}  // namespace

TEST(LidarCollisionCached, SameAsReferenceOnRandomScansWithChangingGeometry) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(geometries().size()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LidarCollisionConfig config;
  LidarCollision detector(config);
  int usable = 0, collisions = 0, wrapped = 0;
  Geometry g = geometries()[0];
  for (int k = 0; k < 4000; ++k) {
    if (u(rng) < 0.15) g = geometries()[pick(rng)];  // geometry changes mid-stream
    if (u(rng) < 0.05) g.angle_min += 0.01;          // a small change must recompute too
    if (u(rng) < 0.05) {
      // New thresholds and laser pose (the yaw is part of the cached geometry).
      config.trip_distance_m = 0.5 * u(rng);
      config.min_cluster_beams = 1 + static_cast<int>(5 * u(rng));
      config.max_gap_beams = static_cast<int>(4 * u(rng));
      config.laser_yaw_rad = (u(rng) < 0.5) ? 0.0 : 2.0 * M_PI * (u(rng) - 0.5);
      config.laser_offset_x_m = 0.3 * (u(rng) - 0.5);
      detector.setConfig(config);
    }
    const double range_min = (u(rng) < 0.2) ? 0.0 : 0.05;
    const double range_max = (u(rng) < 0.2) ? 5.0 : 12.0;
    const std::vector<float> ranges = randomRanges(&rng, g.size, range_min, range_max);
    LidarScanView v(g.angle_min, g.increment, range_min, range_max, ranges.data(), ranges.size());
    const LidarCollisionResult cached = detector.process(v);
    const LidarCollisionResult reference = lidarCollisionReference(detector.config(), v);
    ASSERT_TRUE(sameResult(cached, reference)) << "scan " << k << ", " << g.size << " beams";
    usable += cached.usable;
    collisions += cached.collision;
    // A cluster across a ring's seam: the first and the last beam are hits (each evaluated alone).
    const auto hit = [&](std::size_t i) {
      LidarScanView one = v;
      one.angle_min_rad = v.angle_min_rad + static_cast<double>(i) * v.angle_increment_rad;
      one.ranges = &ranges[i];
      one.size = 1;
      return lidarCollisionReference(detector.config(), one).hit_beams == 1;
    };
    if (g.size >= 359 && hit(0) && hit(g.size - 1)) ++wrapped;
  }
  // The stream exercised what it is meant to (counts of this seed; any seed gives hundreds).
  EXPECT_GT(usable, 3000);
  EXPECT_GT(collisions, 500);
  EXPECT_LT(collisions, usable);
  EXPECT_GT(wrapped, 10);
}

TEST(LidarCollisionCached, GeometryIsRecomputedExactlyWhenItChanges) {
  std::vector<float> ranges(360, kInf);
  for (int i = 178; i <= 182; ++i) ranges[i] = 0.3f;
  LidarScanView v = ringScan(ranges);
  LidarCollision d{LidarCollisionConfig()};
  EXPECT_EQ(d.geometryUpdates(), 0u);
  EXPECT_TRUE(d.process(v).collision);  // default pose: 0.30 m ahead of the laser trips (see the other tests)
  EXPECT_TRUE(d.process(v).collision);
  EXPECT_EQ(d.geometryUpdates(), 1u);  // same geometry: reused

  v.range_max_m = 20.0;  // range limits are not geometry
  d.process(v);
  EXPECT_EQ(d.geometryUpdates(), 1u);

  v.angle_min_rad = 0.0;  // beam 180 now looks straight back: x = 0.12 - 0.3 = -0.18, clearance -0.074
  LidarCollisionResult r = d.process(v);
  EXPECT_EQ(d.geometryUpdates(), 2u);
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(sameResult(r, lidarCollisionReference(d.config(), v)));

  v.angle_increment_rad = -2.0 * M_PI / 360.0;
  EXPECT_TRUE(sameResult(d.process(v), lidarCollisionReference(d.config(), v)));
  EXPECT_EQ(d.geometryUpdates(), 3u);

  v.size = 181;  // a shorter scan over the same array
  EXPECT_TRUE(sameResult(d.process(v), lidarCollisionReference(d.config(), v)));
  EXPECT_EQ(d.geometryUpdates(), 4u);

  LidarCollisionConfig c = d.config();
  c.trip_distance_m = 0.1;  // thresholds are not geometry
  d.setConfig(c);
  EXPECT_TRUE(sameResult(d.process(v), lidarCollisionReference(d.config(), v)));
  EXPECT_EQ(d.geometryUpdates(), 4u);
  c.laser_yaw_rad = M_PI / 2.0;  // the laser yaw is
  d.setConfig(c);
  EXPECT_TRUE(sameResult(d.process(v), lidarCollisionReference(d.config(), v)));
  EXPECT_EQ(d.geometryUpdates(), 5u);

  // Unusable scans leave the cache alone.
  v.angle_increment_rad = 0.0;
  EXPECT_FALSE(d.process(v).usable);
  v.size = 0;
  EXPECT_FALSE(d.process(v).usable);
  EXPECT_EQ(d.geometryUpdates(), 5u);
}

TEST(LidarCollisionCached, WrappedClusterAndALaterOneOnARing) {
  // Ring of 360 beams, laser at the footprint centre, trip 0.25 m (clearance of a 0.4 m return straight
  // back: 0.4 - 0.254 = 0.146, a hit). Beams 358, 359, 0, 1 wrap across the seam (4 hits); beams 3, 4 are a
  // second cluster (2 hits) one non-hit beam after it (beam 2), bridged with max_gap_beams 1: one cluster of
  // 6 hits, whose second pass continues past beam 1.
  std::vector<float> ranges(360, kInf);
  for (int i : {358, 359, 0, 1, 3, 4}) ranges[i] = 0.4f;
  const LidarScanView v = ringScan(ranges);
  LidarCollisionConfig c;
  c.laser_offset_x_m = 0.0;
  c.trip_distance_m = 0.25;
  LidarCollision d(c);
  LidarCollisionResult r = d.process(v);
  EXPECT_EQ(r.hit_beams, 6);
  EXPECT_EQ(r.largest_cluster_beams, 6);
  EXPECT_TRUE(sameResult(r, lidarCollisionReference(c, v)));
  c.max_gap_beams = 0;  // not bridged: 4 across the seam, 2 after
  d.setConfig(c);
  r = d.process(v);
  EXPECT_EQ(r.largest_cluster_beams, 4);
  EXPECT_TRUE(sameResult(r, lidarCollisionReference(c, v)));
}
