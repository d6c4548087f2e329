#include "badgr_drivers/core/lidar_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "badgr_drivers/core/config_check.hpp"

namespace badgr_drivers {

namespace {
// Shared by both paths: the checks before any beam is looked at. False: the scan is not used (out says why).
bool checkScan(const LidarScanView& scan, LidarCollisionResult* out) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out->nearest_range_m = nan;
  out->nearest_bearing_rad = nan;
  out->footprint_clearance_m = nan;
  if (scan.size == 0 || scan.ranges == nullptr) {
    out->issues |= LIDAR_ISSUE_EMPTY;
    return false;
  }
  if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(scan.angle_increment_rad) ||
      scan.angle_increment_rad == 0.0 || std::isnan(scan.range_min_m) || std::isnan(scan.range_max_m) ||
      scan.range_max_m <= scan.range_min_m) {
    out->issues |= LIDAR_ISSUE_BAD_GEOMETRY;
    return false;
  }
  return true;
}

// Shared by both paths: the verdict once the beams are counted into out.
LidarCollisionResult finishScan(LidarCollisionResult out, int min_cluster_beams) {
  // On a ring the second pass may count a wrapped cluster twice; it cannot hold more than all hits.
  out.largest_cluster_beams = std::min(out.largest_cluster_beams, out.hit_beams);
  if (out.valid_beams == 0 && out.no_return_beams == 0) {
    out.issues |= LIDAR_ISSUE_NO_VALID_BEAM;
    return out;
  }
  out.usable = true;
  out.collision = out.largest_cluster_beams >= min_cluster_beams;
  return out;
}

// Beams per class (lidarCollisionReference's if-chain: NaN, no return, -inf, <= 0, below range_min, valid).
struct BeamCounts {
  std::int64_t nan = 0, no_return = 0, neg_inf = 0, zero = 0, below_min = 0, valid = 0, hit = 0;
};

// The cached path's first pass: each beam's class, footprint clearance (+inf for a beam that is not valid)
// and hit, as 0/1 sums and selects without branches, so that it vectorises (also with AVX2 where the CPU
// has it: same IEEE results, the file is built with -ffp-contract=off). The 64-bit counters fill the same
// lanes as the doubles (narrower ones, or a byte array of hits, make the compiler shuffle and spill). The
// arithmetic is footprintClearance()'s and the class tests are the reference's (a float compared with a
// double is compared as a double).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
BeamCounts classifyBeams(const float* ranges, const double* cos_a, const double* sin_a, std::size_t n,
                         double ox, double oy, double half_length, double half_width, double range_min,
                         double range_max, double trip, double* clearance) {
  const double inf = std::numeric_limits<double>::infinity();
  std::int64_t nan = 0, no_return = 0, neg_inf = 0, zero = 0, below_min = 0, valid = 0, hit = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = ranges[i];
    const double dx = std::fabs(ox + r * cos_a[i]) - half_length;
    const double dy = std::fabs(oy + r * sin_a[i]) - half_width;
    const double ex = dx < 0.0 ? 0.0 : dx;  // std::max(dx, 0.0)
    const double ey = dy < 0.0 ? 0.0 : dy;
    const double outside = std::sqrt(ex * ex + ey * ey);
    const double inside = dx < dy ? dy : dx;  // std::max(dx, dy)
    const double c = ((dx > 0.0) | (dy > 0.0)) ? outside : inside;
    const bool is_nan = r != r;
    const bool is_no_return = (r == inf) | (r >= range_max);  // all compares are false for NaN
    const bool is_neg_inf = !is_no_return & (r == -inf);
    const bool is_zero = !is_no_return & !is_neg_inf & (r <= 0.0);
    const bool is_below_min = !is_no_return & (r > 0.0) & (r < range_min);
    const bool is_valid = !is_no_return & (r > 0.0) & (r >= range_min);
    nan += is_nan;
    no_return += is_no_return;
    neg_inf += is_neg_inf;
    zero += is_zero;
    below_min += is_below_min;
    valid += is_valid;
    hit += is_valid & (c < trip);
    clearance[i] = is_valid ? c : inf;
  }
  BeamCounts counts;
  counts.nan = nan;
  counts.no_return = no_return;
  counts.neg_inf = neg_inf;
  counts.zero = zero;
  counts.below_min = below_min;
  counts.valid = valid;
  counts.hit = hit;
  return counts;
}

// A scan spanning the full circle is treated as a ring: a cluster may wrap from the last beam to the first.
bool isRing(double angle_increment_rad, std::size_t n) {
  return std::fabs(angle_increment_rad) * static_cast<double>(n) >=
         2.0 * M_PI - 0.5 * std::fabs(angle_increment_rad);
}
}  // namespace

std::string LidarCollisionConfig::validate() const {
  return ConfigCheck()
      .above("footprint_length_m", footprint_length_m, 0.0, 10.0, "in (0, 10]")
      .above("footprint_width_m", footprint_width_m, 0.0, 10.0, "in (0, 10]")
      .in("laser_offset_x_m", laser_offset_x_m, -10.0, 10.0, "finite and within 10 m")
      .in("laser_offset_y_m", laser_offset_y_m, -10.0, 10.0, "finite and within 10 m")
      .in("laser_yaw_rad", laser_yaw_rad, -2.0 * M_PI, 2.0 * M_PI, "in [-2 pi, 2 pi]")
      .in("trip_distance_m", trip_distance_m, 0.0, 5.0, "in [0, 5]")
      .count("min_cluster_beams", min_cluster_beams, 1, 10000, "in [1, 10000]")
      .count("max_gap_beams", max_gap_beams, 0, 100, "in [0, 100]")
      .error();
}

double footprintClearance(double x_m, double y_m, double length_m, double width_m) {
  const double dx = std::fabs(x_m) - 0.5 * length_m;
  const double dy = std::fabs(y_m) - 0.5 * width_m;
  if (dx > 0.0 || dy > 0.0) {
    const double ox = std::max(dx, 0.0);
    const double oy = std::max(dy, 0.0);
    return std::sqrt(ox * ox + oy * oy);
  }
  return std::max(dx, dy);
}

LidarCollision::LidarCollision(const LidarCollisionConfig& config) {
  setConfig(config);
}

void LidarCollision::setConfig(const LidarCollisionConfig& config) {
  requireValid(config, "LidarCollisionConfig");
  config_ = config;
}

LidarCollisionResult lidarCollisionReference(const LidarCollisionConfig& config, const LidarScanView& scan) {
  LidarCollisionResult out;
  if (!checkScan(scan, &out)) return out;
  const double range_min = std::max(0.0, scan.range_min_m);
  const std::size_t n = scan.size;
  const bool ring = isRing(scan.angle_increment_rad, n);

  double best_clearance = std::numeric_limits<double>::infinity();
  int cluster = 0;                     // hits in the running cluster
  int gap = config.max_gap_beams + 1;  // non-hits since the last hit (starts "no cluster")
  const std::size_t passes = ring ? 2 * n : n;
  for (std::size_t k = 0; k < passes; ++k) {
    const std::size_t i = k % n;
    const bool first_pass = k < n;
    const float r = scan.ranges[i];
    bool hit = false;
    bool valid = false;
    if (std::isnan(r)) {
      if (first_pass) out.issues |= LIDAR_ISSUE_NAN;
    } else if (r == std::numeric_limits<float>::infinity() || r >= scan.range_max_m) {
      if (first_pass) ++out.no_return_beams;
    } else if (r == -std::numeric_limits<float>::infinity()) {
      if (first_pass) out.issues |= LIDAR_ISSUE_NEG_INF;
    } else if (r <= 0.0f) {
      if (first_pass) out.issues |= LIDAR_ISSUE_ZERO;
    } else if (r < range_min) {
      if (first_pass) out.issues |= LIDAR_ISSUE_BELOW_MIN;
    } else {
      valid = true;
    }
    if (valid) {
      const double bearing = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      const double a = bearing + config.laser_yaw_rad;
      const double x = config.laser_offset_x_m + r * std::cos(a);
      const double y = config.laser_offset_y_m + r * std::sin(a);
      const double c = footprintClearance(x, y, config.footprint_length_m, config.footprint_width_m);
      hit = c < config.trip_distance_m;
      if (first_pass) {
        ++out.valid_beams;
        if (hit) ++out.hit_beams;
        if (c < best_clearance) {
          best_clearance = c;
          out.nearest_range_m = r;
          out.nearest_bearing_rad = static_cast<float>(bearing);
          out.footprint_clearance_m = static_cast<float>(c);
        }
      }
    }
    if (hit) {
      cluster = (gap <= config.max_gap_beams) ? cluster + 1 : 1;
      gap = 0;
      out.largest_cluster_beams = std::max(out.largest_cluster_beams, cluster);
    } else {
      ++gap;
    }
  }
  return finishScan(out, config.min_cluster_beams);
}


void LidarCollision::updateGeometry(const LidarScanView& scan) {
  if (geometry_valid_ && scan.size == geometry_size_ && scan.angle_min_rad == geometry_angle_min_rad_ &&
      scan.angle_increment_rad == geometry_increment_rad_ && config_.laser_yaw_rad == geometry_yaw_rad_)
    return;
  const std::size_t n = scan.size;
  // assign() reuses the capacity: a scan size seen before allocates nothing.
  cos_.assign(n, 0.0);
  sin_.assign(n, 0.0);
  clearance_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    // The same expressions as lidarCollisionReference(), so the products below are bit for bit the same.
    const double bearing = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const double a = bearing + config_.laser_yaw_rad;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
  ring_ = isRing(scan.angle_increment_rad, n);
  geometry_angle_min_rad_ = scan.angle_min_rad;
  geometry_increment_rad_ = scan.angle_increment_rad;
  geometry_yaw_rad_ = config_.laser_yaw_rad;
  geometry_size_ = n;
  geometry_valid_ = true;
  ++geometry_updates_;
}

LidarCollisionResult LidarCollision::process(const LidarScanView& scan) {
  LidarCollisionResult out;
  if (!checkScan(scan, &out)) return out;
  updateGeometry(scan);
  const std::size_t n = scan.size;
  const float* ranges = scan.ranges;
  const double range_min = std::max(0.0, scan.range_min_m);
  const double trip = config_.trip_distance_m;
  const int max_gap = config_.max_gap_beams;
  const BeamCounts counts =
      classifyBeams(ranges, cos_.data(), sin_.data(), n, config_.laser_offset_x_m, config_.laser_offset_y_m,
                    0.5 * config_.footprint_length_m, 0.5 * config_.footprint_width_m, range_min,
                    scan.range_max_m, trip, clearance_.data());
  const double* clearance = clearance_.data();

  // The return nearest the footprint: the first beam of the smallest clearance (invalid beams have +inf),
  // kept in 4 lanes so that the compares do not wait on each other; each lane keeps its first minimum, so
  // the smallest value with, on a tie, the smallest index is the reference's.
  constexpr std::size_t kLanes = 4;
  double lane_min[kLanes];
  std::size_t lane_best[kLanes];
  for (std::size_t k = 0; k < kLanes; ++k) {
    lane_min[k] = std::numeric_limits<double>::infinity();
    lane_best[k] = n;
  }
  std::size_t b = 0;
  for (; b + kLanes <= n; b += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) {
      if (clearance[b + k] < lane_min[k]) {
        lane_min[k] = clearance[b + k];
        lane_best[k] = b + k;
      }
    }
  }
  for (; b < n; ++b) {  // the tail: later indices than every lane's, so a tie keeps the lane's
    if (clearance[b] < lane_min[0]) {
      lane_min[0] = clearance[b];
      lane_best[0] = b;
    }
  }
  double best_clearance = lane_min[0];
  std::size_t best = lane_best[0];  // n: none
  for (std::size_t k = 1; k < kLanes; ++k) {
    if (lane_min[k] < best_clearance || (lane_min[k] == best_clearance && lane_best[k] < best)) {
      best_clearance = lane_min[k];
      best = lane_best[k];
    }
  }

  // Clusters of hits (none without hits; an invalid beam's +inf is no hit).
  int cluster = 0;        // hits in the running cluster
  int gap = max_gap + 1;  // non-hits since the last hit (starts "no cluster")
  int largest = 0;
  const int hit_beams = static_cast<int>(counts.hit);
  for (std::size_t i = 0; i < n && hit_beams > 0; ++i) {
    if (clearance[i] < trip) {
      cluster = (gap <= max_gap) ? cluster + 1 : 1;
      gap = 0;
      largest = std::max(largest, cluster);
    } else {
      ++gap;
    }
  }
  if (ring_ && hit_beams > 0) {
    // The cluster running at the last beam may continue at the first. Once the running cluster has ended
    // (gap > max_gap) the second pass could only repeat clusters of the first, so it stops there.
    for (std::size_t i = 0; i < n && gap <= max_gap; ++i) {
      if (clearance[i] < trip) {
        ++cluster;
        gap = 0;
        largest = std::max(largest, cluster);
      } else {
        ++gap;
      }
    }
  }
  if (counts.nan) out.issues |= LIDAR_ISSUE_NAN;
  if (counts.neg_inf) out.issues |= LIDAR_ISSUE_NEG_INF;
  if (counts.zero) out.issues |= LIDAR_ISSUE_ZERO;
  if (counts.below_min) out.issues |= LIDAR_ISSUE_BELOW_MIN;
  out.valid_beams = static_cast<int>(counts.valid);
  out.no_return_beams = static_cast<int>(counts.no_return);
  out.hit_beams = hit_beams;
  out.largest_cluster_beams = largest;
  if (best < n) {
    out.nearest_range_m = ranges[best];
    out.nearest_bearing_rad =
        static_cast<float>(scan.angle_min_rad + static_cast<double>(best) * scan.angle_increment_rad);
    out.footprint_clearance_m = static_cast<float>(best_clearance);
  }
  return finishScan(out, config_.min_cluster_beams);
}

}  // namespace badgr_drivers
