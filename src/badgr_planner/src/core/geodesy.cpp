#include "badgr_planner/geodesy.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace badgr_planner {

GoalInRobotFrame goalInRobotFrame(const GeoPoint& robot, double heading_rad, const GeoPoint& goal) {
  const GeographicLib::LocalCartesian enu(robot.latitude_deg, robot.longitude_deg, 0.0,
                                          GeographicLib::Geocentric::WGS84());
  double e = 0.0, n = 0.0, u = 0.0;
  enu.Forward(goal.latitude_deg, goal.longitude_deg, 0.0, e, n, u);
  GoalInRobotFrame g;
  g.east_m = e;
  g.north_m = n;
  // base_link x points along the heading: rotate ENU by -heading.
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  g.position = Eigen::Vector2d(c * e + s * n, -s * e + c * n);
  g.distance_m = std::hypot(e, n);
  g.bearing_rad = std::atan2(g.position.y(), g.position.x());
  return g;
}

std::string validateCoordinate(const GeoPoint& p) {
  if (!std::isfinite(p.latitude_deg) || !std::isfinite(p.longitude_deg))
    return "latitude/longitude not finite";
  if (p.latitude_deg < -90.0 || p.latitude_deg > 90.0) return "latitude outside [-90, 90] deg";
  if (p.longitude_deg < -180.0 || p.longitude_deg > 180.0) return "longitude outside [-180, 180] deg";
  return "";
}

double geodesicDistance(const GeoPoint& a, const GeoPoint& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.latitude_deg, a.longitude_deg, b.latitude_deg, b.longitude_deg,
                                           s12);
  return s12;
}

GeoPoint parseGoal(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw std::invalid_argument("goal '" + text + "' must be 'latitude,longitude'");
  GeoPoint p;
  try {
    size_t used = 0;
    const std::string lat = text.substr(0, comma), lon = text.substr(comma + 1);
    p.latitude_deg = std::stod(lat, &used);
    if (lat.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument("trailing");
    p.longitude_deg = std::stod(lon, &used);
    if (lon.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw std::invalid_argument("goal '" + text + "' must be 'latitude,longitude' in degrees");
  }
  const std::string why = validateCoordinate(p);
  if (!why.empty()) throw std::invalid_argument("goal '" + text + "': " + why);
  return p;
}

}  // namespace badgr_planner
