/**
 * @brief GPS goal handling: the goal in the robot frame from the robot's fix and ENU compass heading.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_GEODESY_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_GEODESY_HPP_

#include <Eigen/Core>

#include <string>

namespace badgr_planner {

struct GeoPoint {
  double latitude_deg = 0.0;   ///< WGS84 [deg]
  double longitude_deg = 0.0;  ///< WGS84 [deg]
};

struct GoalInRobotFrame {
  Eigen::Vector2d position;  ///< (x forward, y left) [m]
  double east_m = 0.0;       ///< goal east of the robot [m]
  double north_m = 0.0;      ///< goal north of the robot [m]
  double distance_m = 0.0;   ///< horizontal distance [m]
  double bearing_rad = 0.0;  ///< atan2(y, x) in base_link, counter-clockwise [rad]
};

/**
 * @brief Goal relative to the robot: local ENU (GeographicLib LocalCartesian about the robot's fix,
 * both points at height 0), rotated by the ENU heading (east = 0, counter-clockwise) into base_link.
 */
GoalInRobotFrame goalInRobotFrame(const GeoPoint& robot, double heading_rad, const GeoPoint& goal);

/// Empty if the coordinate is finite and in range, else the reason.
std::string validateCoordinate(const GeoPoint& p);

/// Geodesic distance (WGS84) between two points [m].
double geodesicDistance(const GeoPoint& a, const GeoPoint& b);

/// Parses "lat,lon" (spaces allowed); throws std::invalid_argument with the reason.
GeoPoint parseGoal(const std::string& text);

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_GEODESY_HPP_
