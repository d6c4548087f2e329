// Goal in the robot frame from a GPS fix and an ENU heading.
#include "badgr_planner/geodesy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bp = badgr_planner;

namespace {
// Richmond Field Station, the released code's default goal area.
const bp::GeoPoint kRobot{37.915021, -122.334439};
// One degree of latitude at 37.9 deg is ~111.0 km; 100 m north is 100 / 111000 deg = 0.000901 deg.
// WGS84 meridional radius of curvature at 37.915 deg: M = a (1 - e^2) / (1 - e^2 sin^2)^1.5 = 6359.9 km,
// so 100 m is 100 / 6359900 rad = 0.00090089 deg.
constexpr double kNorth100mDeg = 100.0 / 6359900.0 * 180.0 / M_PI;
}  // namespace

TEST(Geodesy, GoalNorthHeadingNorth) {
  const bp::GeoPoint goal{kRobot.latitude_deg + kNorth100mDeg, kRobot.longitude_deg};
  // Heading north = ENU yaw +pi/2: the goal is straight ahead.
  const auto g = bp::goalInRobotFrame(kRobot, M_PI / 2, goal);
  EXPECT_NEAR(g.north_m, 100.0, 0.05);
  EXPECT_NEAR(g.east_m, 0.0, 1e-6);
  EXPECT_NEAR(g.position.x(), 100.0, 0.05);
  EXPECT_NEAR(g.position.y(), 0.0, 1e-6);
  EXPECT_NEAR(g.bearing_rad, 0.0, 1e-6);
  EXPECT_NEAR(g.distance_m, 100.0, 0.05);
  EXPECT_NEAR(bp::geodesicDistance(kRobot, goal), 100.0, 0.05);
}

TEST(Geodesy, HeadingEastGoalNorthIsToTheLeft) {
  const bp::GeoPoint goal{kRobot.latitude_deg + kNorth100mDeg, kRobot.longitude_deg};
  // Heading east (yaw 0): north is +y (left, counter-clockwise).
  const auto g = bp::goalInRobotFrame(kRobot, 0.0, goal);
  EXPECT_NEAR(g.position.x(), 0.0, 1e-6);
  EXPECT_NEAR(g.position.y(), 100.0, 0.05);
  EXPECT_NEAR(g.bearing_rad, M_PI / 2, 1e-6);
  // Heading west (yaw pi): north is to the right.
  const auto w = bp::goalInRobotFrame(kRobot, M_PI, goal);
  EXPECT_NEAR(w.position.y(), -100.0, 0.05);
  EXPECT_NEAR(w.bearing_rad, -M_PI / 2, 1e-6);
}

TEST(Geodesy, GoalEast) {
  // Prime vertical radius N = a / sqrt(1 - e^2 sin^2) = 6386.0 km; a parallel has radius N cos(lat).
  const double lat = kRobot.latitude_deg * M_PI / 180.0;
  const double e2 = 0.00669437999014, a = 6378137.0;
  const double n = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  const double east50mDeg = 50.0 / (n * std::cos(lat)) * 180.0 / M_PI;
  const bp::GeoPoint goal{kRobot.latitude_deg, kRobot.longitude_deg + east50mDeg};
  // Heading north-east (yaw pi/4): east is 45 deg to the right.
  const auto g = bp::goalInRobotFrame(kRobot, M_PI / 4, goal);
  EXPECT_NEAR(g.east_m, 50.0, 0.01);
  EXPECT_NEAR(g.north_m, 0.0, 0.01);  // the parallel curves away from the tangent plane by ~0.0002 m
  EXPECT_NEAR(g.position.x(), 50.0 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(g.position.y(), -50.0 / std::sqrt(2.0), 0.01);
}

TEST(Geodesy, Validation) {
  EXPECT_EQ(bp::validateCoordinate({37.9, -122.3}), "");
  EXPECT_NE(bp::validateCoordinate({91.0, 0.0}), "");
  EXPECT_NE(bp::validateCoordinate({0.0, -180.5}), "");
  EXPECT_NE(bp::validateCoordinate({std::nan(""), 0.0}), "");
  EXPECT_NE(bp::validateCoordinate({0.0, INFINITY}), "");
}

TEST(Geodesy, ParseGoal) {
  const auto p = bp::parseGoal("37.915, -122.334");
  EXPECT_DOUBLE_EQ(p.latitude_deg, 37.915);
  EXPECT_DOUBLE_EQ(p.longitude_deg, -122.334);
  EXPECT_THROW(bp::parseGoal("37.915"), std::invalid_argument);
  EXPECT_THROW(bp::parseGoal("abc,1"), std::invalid_argument);
  EXPECT_THROW(bp::parseGoal("1,2x"), std::invalid_argument);
  EXPECT_THROW(bp::parseGoal("95,1"), std::invalid_argument);
}
