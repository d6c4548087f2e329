/**
 * @brief Conversions between ROS messages and the core's types, in one place.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CONVERSIONS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CONVERSIONS_HPP_

#include "badgr_planner/planner_settings.hpp"
#include "badgr_planner/types.hpp"

#include <badgr_msgs/Plan.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

namespace badgr_planner {

struct Conversions {
  /**
   * @brief rgb8 bytes of the model's size from an Image (rgb8, bgr8, rgba8, bgra8, mono8; resized with
   * area interpolation if its size differs). Throws std::runtime_error on an unsupported encoding.
   */
  static void imageToRgb(const sensor_msgs::Image& msg, int height, int width,
                         std::vector<std::uint8_t>& out);
  /// Finite returns within [range_min, range_max] as points in base_link.
  static void scanToPoints(const sensor_msgs::LaserScan& scan, const LaserPose& laser,
                           std::vector<Eigen::Vector2f>& points);
  /// The chosen plan into a Plan message: per step of `plan` (H x 2) its command, and the predictions of
  /// sample `best` (collision and bumpy probability, position in the robot frame); its reward.
  static void fillPlan(const ActionSequence& plan, const Predictions& pred, int best, float reward,
                       badgr_msgs::Plan* out);
  /// Markers: a subset of candidates coloured by predicted collision (red) / bumpiness (blue), free
  /// ones green; the chosen plan (white, thick); the goal direction (arrow).
  static visualization_msgs::MarkerArrayPtr candidatesToMarkers(const Predictions& pred, int best,
                                                                int max_candidates,
                                                                const Eigen::Vector2f& goal,
                                                                const std_msgs::Header& header);
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CONVERSIONS_HPP_
