// Achieved control rate over the last second of ROS time.
#include "badgr_planner/rate_monitor.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using badgr_planner::RateMonitor;

TEST(RateMonitor, SteadyFourHertz) {
  RateMonitor m;
  m.tick(10.0);
  EXPECT_DOUBLE_EQ(m.rateHz(), 0.0);  // one tick: no interval yet
  EXPECT_FALSE(m.full());
  for (int k = 1; k <= 8; ++k) m.tick(10.0 + 0.25 * k);
  // window (11, 12]: ticks 11.25 .. 12.0 end 4 intervals starting at 11.0: 4 / 1.0 s = 4 Hz
  EXPECT_NEAR(m.rateHz(), 4.0, 1e-9);
  EXPECT_TRUE(m.full());
  EXPECT_NEAR(m.lastIntervalS(), 0.25, 1e-12);
  EXPECT_FALSE(m.missed(4.0));  // 4 >= 3.6
  EXPECT_TRUE(m.missed(10.0));  // asked for 10 Hz: 4 < 9
}

TEST(RateMonitor, NoWarningBeforeAWholeWindow) {
  // Two ticks 0.5 s apart (2 Hz) in the first second: not full yet, so no miss is reported.
  RateMonitor m;
  m.tick(0.0);
  m.tick(0.5);
  EXPECT_NEAR(m.rateHz(), 2.0, 1e-12);
  EXPECT_FALSE(m.missed(4.0));
  m.tick(1.0);  // now (0, 1] is covered from the tick at 0: 2 Hz < 3.6
  EXPECT_TRUE(m.missed(4.0));
}

TEST(RateMonitor, SlowPlannerAndStall) {
  // rtf 4 with a 100 ms (wall) step: 0.4 s of sim time per step: 1 / 0.4 = 2.5 Hz, below 0.9 x 4 Hz = 3.6.
  RateMonitor m;
  for (int k = 0; k <= 5; ++k) m.tick(0.4 * k);
  EXPECT_NEAR(m.rateHz(), 2.5, 1e-9);  // window (1, 2]: ticks 1.2, 1.6, 2.0 after 0.8: 3 / 1.2 s
  EXPECT_TRUE(m.full());
  EXPECT_TRUE(m.missed(4.0));   // 2.5 < 3.6
  EXPECT_FALSE(m.missed(2.7));  // 2.5 >= 0.9 x 2.7 = 2.43
  // A stall: the next tick 2 s later. Window (2, 4]: one interval of 2 s: 0.5 Hz at once.
  m.tick(4.0);
  EXPECT_NEAR(m.rateHz(), 0.5, 1e-9);
}

TEST(RateMonitor, ClockGoingBackClears) {
  RateMonitor m;
  for (int k = 0; k <= 4; ++k) m.tick(5.0 + 0.1 * k);
  EXPECT_NEAR(m.rateHz(), 10.0, 1e-6);
  m.tick(0.0);  // sim reset
  EXPECT_DOUBLE_EQ(m.rateHz(), 0.0);
  EXPECT_FALSE(m.full());
  EXPECT_THROW(RateMonitor(0.0), std::invalid_argument);
}
