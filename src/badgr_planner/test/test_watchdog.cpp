// Staleness watchdog of the planner's inputs.
#include "badgr_planner/watchdog.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace bp = badgr_planner;

TEST(Watchdog, NeverReceivedIsStale) {
  bp::Watchdog w;
  w.addInput("camera", 0.5);
  w.addInput("gps", 2.0);
  EXPECT_EQ(w.stale(10.0).size(), 2u);
  EXPECT_NE(w.describe(10.0).find("camera (never received)"), std::string::npos);
}

TEST(Watchdog, AgeLimits) {
  bp::Watchdog w;
  w.addInput("camera", 0.5);
  w.addInput("gps", 2.0);
  w.stamp("camera", 10.0);
  w.stamp("gps", 9.0);
  EXPECT_TRUE(w.stale(10.4).empty());  // camera 0.4 s <= 0.5, gps 1.4 s <= 2
  auto s = w.stale(10.6);              // camera 0.6 s > 0.5
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], "camera");
  s = w.stale(11.5);  // camera 1.5 s, gps 2.5 s: both
  EXPECT_EQ(s.size(), 2u);
  w.stamp("camera", 11.5);
  w.stamp("gps", 11.5);
  EXPECT_TRUE(w.stale(11.5).empty());
}

TEST(Watchdog, FutureStampsAreStale) {
  // A stamp 5 s ahead of the clock (bad clock or a sim reset) must not count as fresh.
  bp::Watchdog w;
  w.addInput("odom", 0.5);
  w.stamp("odom", 15.0);
  EXPECT_EQ(w.stale(10.0).size(), 1u);
}

TEST(Watchdog, ClearAndBadConfig) {
  bp::Watchdog w;
  w.addInput("odom", 0.5);
  w.stamp("odom", 1.0);
  EXPECT_TRUE(w.stale(1.1).empty());
  w.clear();
  EXPECT_EQ(w.stale(1.1).size(), 1u);
  EXPECT_THROW(w.addInput("x", 0.0), std::invalid_argument);
  EXPECT_THROW(w.stamp("unknown", 1.0), std::invalid_argument);
}
