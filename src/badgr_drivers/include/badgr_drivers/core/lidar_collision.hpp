/**
 * @file lidar_collision.hpp
 * @brief ROS-free LIDAR collision detector: a return inside the robot footprint inflated by a trip distance.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_LIDAR_COLLISION_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_LIDAR_COLLISION_HPP_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace badgr_drivers {

/** @brief Parameters of the LIDAR collision detector (units in the names). */
struct LidarCollisionConfig {
  double footprint_length_m = 0.508;  ///< robot length along base_link x (Jackal: 508 mm)
  double footprint_width_m = 0.430;   ///< robot width along base_link y (Jackal: 430 mm)
  double laser_offset_x_m =
      0.12;  ///< laser origin in base_link (footprint centre), x (the simulator's laser)
  double laser_offset_y_m = 0.0;  ///< laser origin in base_link, y
  double laser_yaw_rad = 0.0;     ///< laser frame yaw relative to base_link
  double trip_distance_m = 0.2;   ///< a return closer than this to the footprint is a hit
  int min_cluster_beams = 3;      ///< hits in one cluster needed to report a collision
  int max_gap_beams = 1;          ///< non-hit beams bridged inside one cluster

  /** @brief Empty string when valid, else a description of the first problem. */
  std::string validate() const;

  /**
   * @brief f(name, &LidarCollisionConfig::field) for each ROS parameter, in reading order (the shell's
   *        readConfig, the binding): the robot profile's laser_x_m, laser_y_m come after the old names
   *        laser_offset_x_m, laser_offset_y_m of the same fields, so the new names win.
   */
  template <typename F>
  static void forEachParam(F&& f) {
    using C = LidarCollisionConfig;
    f("footprint_length_m", &C::footprint_length_m);
    f("footprint_width_m", &C::footprint_width_m);
    f("laser_offset_x_m", &C::laser_offset_x_m);
    f("laser_offset_y_m", &C::laser_offset_y_m);
    f("laser_x_m", &C::laser_offset_x_m);
    f("laser_y_m", &C::laser_offset_y_m);
    f("laser_yaw_rad", &C::laser_yaw_rad);
    f("trip_distance_m", &C::trip_distance_m);
    f("min_cluster_beams", &C::min_cluster_beams);
    f("max_gap_beams", &C::max_gap_beams);
  }
};

/** @brief A view of one scan (REP 117 semantics for the special values). */
struct LidarScanView {
  LidarScanView() = default;
  /** @brief The view of one scan, its fields in sensor_msgs/LaserScan's order (the ranges are not copied). */
  LidarScanView(double angle_min, double angle_increment, double range_min, double range_max,
                const float* ranges_begin, std::size_t count)
      : angle_min_rad(angle_min),
        angle_increment_rad(angle_increment),
        range_min_m(range_min),
        range_max_m(range_max),
        ranges(ranges_begin),
        size(count) {}

  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  const float* ranges = nullptr;
  std::size_t size = 0;
};

/** @brief Bit flags of the input problems met in one scan (for throttled logging). */
enum LidarIssue : std::uint32_t {
  LIDAR_ISSUE_NONE = 0,
  LIDAR_ISSUE_EMPTY = 1u << 0,          ///< no beams: the scan is not used
  LIDAR_ISSUE_BAD_GEOMETRY = 1u << 1,   ///< angle_increment 0/NaN, range limits NaN or inverted: not used
  LIDAR_ISSUE_NO_VALID_BEAM = 1u << 2,  ///< every beam NaN / -inf / zero / below range_min: not used
  LIDAR_ISSUE_NAN = 1u << 3,            ///< some beams NaN (ignored)
  LIDAR_ISSUE_NEG_INF = 1u << 4,        ///< some beams -inf ("too close to measure", ignored)
  LIDAR_ISSUE_ZERO = 1u << 5,           ///< some beams <= 0 (ignored)
  LIDAR_ISSUE_BELOW_MIN = 1u << 6,      ///< some beams below range_min (ignored)
};

/** @brief Outcome of one scan. */
struct LidarCollisionResult {
  bool usable = false;     ///< false: the scan could not be evaluated (see issues)
  bool collision = false;  ///< largest hit cluster >= min_cluster_beams
  std::uint32_t issues = LIDAR_ISSUE_NONE;
  float nearest_range_m;          ///< range of the valid return nearest the footprint (NaN if none)
  float nearest_bearing_rad;      ///< its bearing in the laser frame (NaN if none)
  float footprint_clearance_m;    ///< its distance outside the footprint, < 0 inside (NaN if none)
  int valid_beams = 0;            ///< finite returns within [range_min, range_max)
  int no_return_beams = 0;        ///< +inf or >= range_max: nothing within range
  int hit_beams = 0;              ///< valid returns within the trip distance
  int largest_cluster_beams = 0;  ///< hits in the largest cluster
};

/**
 * @brief Signed distance from a point (base_link) to the axis-aligned footprint rectangle centred at the
 *        origin: > 0 outside (Euclidean distance), < 0 inside (minus the distance to the nearest edge).
 */
double footprintClearance(double x_m, double y_m, double length_m, double width_m);

/**
 * @brief The straightforward evaluation of one scan (trigonometry per beam, two passes on a ring): the
 *        reference the cached path of LidarCollision is tested and benchmarked against.
 */
LidarCollisionResult lidarCollisionReference(const LidarCollisionConfig& config, const LidarScanView& scan);

/**
 * @brief LIDAR collision detector. The beam directions (cos, sin of bearing + laser yaw) are computed once
 *        per scan geometry (angle_min, angle_increment, size, laser yaw) and reused while it stays the same;
 *        a scan with another geometry recomputes them. No allocation per scan once the geometry is known.
 *        Results are identical (bit for bit) to lidarCollisionReference().
 *        Not thread-safe: process() updates the cache (the ROS shell serialises calls).
 */
class LidarCollision {
 public:
  /** @throws std::invalid_argument when config.validate() reports a problem. */
  explicit LidarCollision(const LidarCollisionConfig& config);

  /** @brief Evaluate one scan. */
  LidarCollisionResult process(const LidarScanView& scan);

  const LidarCollisionConfig& config() const { return config_; }

  /** @brief Replace the thresholds (validated; throws std::invalid_argument). */
  void setConfig(const LidarCollisionConfig& config);

  /** @brief How often the beam geometry was (re)computed (for tests). */
  std::size_t geometryUpdates() const { return geometry_updates_; }

 private:
  /** @brief Recompute the beam table if the scan's geometry differs from the cached one. */
  void updateGeometry(const LidarScanView& scan);

  LidarCollisionConfig config_;
  // Cached beam geometry and the key it was computed for.
  bool geometry_valid_ = false;
  double geometry_angle_min_rad_ = 0.0;
  double geometry_increment_rad_ = 0.0;
  double geometry_yaw_rad_ = 0.0;
  std::size_t geometry_size_ = 0;
  bool ring_ = false;
  std::vector<double> cos_;        ///< cos(bearing_i + laser yaw)
  std::vector<double> sin_;        ///< sin(bearing_i + laser yaw)
  std::vector<double> clearance_;  ///< per-beam footprint clearance of the current scan (+inf: not valid)
  std::size_t geometry_updates_ = 0;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_LIDAR_COLLISION_HPP_
