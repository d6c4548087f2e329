#include "badgr_drivers/core/lidar_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace badgr_drivers {

namespace {
bool finitePositive(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

std::string LidarCollisionConfig::validate() const {
  std::ostringstream err;
  if (!finitePositive(footprint_length_m) || footprint_length_m > 10.0)
    err << "footprint_length_m must be in (0, 10], got " << footprint_length_m;
  else if (!finitePositive(footprint_width_m) || footprint_width_m > 10.0)
    err << "footprint_width_m must be in (0, 10], got " << footprint_width_m;
  else if (!std::isfinite(laser_offset_x_m) || std::fabs(laser_offset_x_m) > 10.0)
    err << "laser_offset_x_m must be finite and within 10 m, got " << laser_offset_x_m;
  else if (!std::isfinite(laser_offset_y_m) || std::fabs(laser_offset_y_m) > 10.0)
    err << "laser_offset_y_m must be finite and within 10 m, got " << laser_offset_y_m;
  else if (!std::isfinite(laser_yaw_rad) || std::fabs(laser_yaw_rad) > 2.0 * M_PI)
    err << "laser_yaw_rad must be in [-2 pi, 2 pi], got " << laser_yaw_rad;
  else if (!std::isfinite(trip_distance_m) || trip_distance_m < 0.0 || trip_distance_m > 5.0)
    err << "trip_distance_m must be in [0, 5], got " << trip_distance_m;
  else if (min_cluster_beams < 1 || min_cluster_beams > 10000)
    err << "min_cluster_beams must be in [1, 10000], got " << min_cluster_beams;
  else if (max_gap_beams < 0 || max_gap_beams > 100)
    err << "max_gap_beams must be in [0, 100], got " << max_gap_beams;
  return err.str();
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
  const std::string err = config.validate();
  if (!err.empty()) throw std::invalid_argument("LidarCollisionConfig: " + err);
  config_ = config;
}

LidarCollisionResult LidarCollision::process(const LidarScanView& scan) const {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  LidarCollisionResult out;
  out.nearest_range_m = nan;
  out.nearest_bearing_rad = nan;
  out.footprint_clearance_m = nan;
  if (scan.size == 0 || scan.ranges == nullptr) {
    out.issues |= LIDAR_ISSUE_EMPTY;
    return out;
  }
  if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(scan.angle_increment_rad) ||
      scan.angle_increment_rad == 0.0 || std::isnan(scan.range_min_m) || std::isnan(scan.range_max_m) ||
      scan.range_max_m <= scan.range_min_m) {
    out.issues |= LIDAR_ISSUE_BAD_GEOMETRY;
    return out;
  }
  const double range_min = std::max(0.0, scan.range_min_m);
  const std::size_t n = scan.size;
  // A scan spanning the full circle is treated as a ring: a cluster may wrap from the last beam to the first.
  const bool ring = std::fabs(scan.angle_increment_rad) * static_cast<double>(n) >=
                    2.0 * M_PI - 0.5 * std::fabs(scan.angle_increment_rad);

  double best_clearance = std::numeric_limits<double>::infinity();
  int cluster = 0;                      // hits in the running cluster
  int gap = config_.max_gap_beams + 1;  // non-hits since the last hit (starts "no cluster")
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
      const double a = bearing + config_.laser_yaw_rad;
      const double x = config_.laser_offset_x_m + r * std::cos(a);
      const double y = config_.laser_offset_y_m + r * std::sin(a);
      const double c = footprintClearance(x, y, config_.footprint_length_m, config_.footprint_width_m);
      hit = c < config_.trip_distance_m;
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
      cluster = (gap <= config_.max_gap_beams) ? cluster + 1 : 1;
      gap = 0;
      out.largest_cluster_beams = std::max(out.largest_cluster_beams, cluster);
    } else {
      ++gap;
    }
  }
  // On a ring the second pass may count a wrapped cluster twice; it cannot hold more than all hits.
  out.largest_cluster_beams = std::min(out.largest_cluster_beams, out.hit_beams);
  if (out.valid_beams == 0 && out.no_return_beams == 0) {
    out.issues |= LIDAR_ISSUE_NO_VALID_BEAM;
    return out;
  }
  out.usable = true;
  out.collision = out.largest_cluster_beams >= config_.min_cluster_beams;
  return out;
}

}  // namespace badgr_drivers
