// Test scans of the LIDAR collision core, shared by test_lidar_collision.cpp and
// test_lidar_collision_cached.cpp: the simulator's ring geometry and a wall ahead.
#ifndef SRC_BADGR_DRIVERS_TEST_GTEST_LIDAR_SCANS_HPP_
#define SRC_BADGR_DRIVERS_TEST_GTEST_LIDAR_SCANS_HPP_

#include <cmath>
#include <limits>
#include <vector>

#include "badgr_drivers/core/lidar_collision.hpp"

namespace lidar_scans {

const float kInf = std::numeric_limits<float>::infinity();
const float kNan = std::numeric_limits<float>::quiet_NaN();

// A 360-beam full-circle scan like the simulator's: angle_min -pi, 1 deg steps, 0.05-12 m; beam 180 looks
// straight ahead. Every beam starts as no return (+inf).
struct Scan {
  std::vector<float> ranges = std::vector<float>(360, kInf);
  double angle_min = -M_PI;
  double increment = 2.0 * M_PI / 360.0;
  double range_min = 0.05;
  double range_max = 12.0;

  badgr_drivers::LidarScanView view() const {
    return badgr_drivers::LidarScanView(angle_min, increment, range_min, range_max, ranges.data(),
                                        ranges.size());
  }

  // A straight wall distance_m ahead of the laser, seen by beams first..last:
  // range = distance / cos(bearing).
  void wallAhead(double distance_m, int first, int last) {
    for (int i = first; i <= last; ++i)
      ranges[static_cast<std::size_t>(i)] = static_cast<float>(distance_m / std::cos((i - 180) * increment));
  }
};

}  // namespace lidar_scans

// The names both LIDAR tests use.
using badgr_drivers::LidarCollision;
using badgr_drivers::LidarCollisionConfig;
using badgr_drivers::LidarCollisionResult;
using badgr_drivers::LidarScanView;
using lidar_scans::kInf;
using lidar_scans::kNan;

#endif  // SRC_BADGR_DRIVERS_TEST_GTEST_LIDAR_SCANS_HPP_
