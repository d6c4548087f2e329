#include <gtest/gtest.h>

#include <limits>

#include "badgr_drivers/core/stamp_guard.hpp"

using badgr_drivers::StampGuard;
using badgr_drivers::StampVerdict;

TEST(StampGuard, Classifies) {
  StampGuard g(1.0);
  EXPECT_FALSE(g.hasStamp());
  EXPECT_EQ(g.check(10.0), StampVerdict::ACCEPT);
  EXPECT_EQ(g.check(10.0), StampVerdict::ACCEPT);       // equal stamps are fine (two sensors, one tick)
  EXPECT_EQ(g.check(9.5), StampVerdict::OUT_OF_ORDER);  // 0.5 s back < 1 s
  EXPECT_DOUBLE_EQ(g.newest(), 10.0);
  EXPECT_EQ(g.check(9.0), StampVerdict::JUMP_BACK);  // 1.0 s back >= 1 s
  EXPECT_DOUBLE_EQ(g.newest(), 9.0);
  EXPECT_EQ(g.check(std::numeric_limits<double>::quiet_NaN()), StampVerdict::NOT_FINITE);
  EXPECT_EQ(g.check(std::numeric_limits<double>::infinity()), StampVerdict::NOT_FINITE);
  EXPECT_EQ(g.check(100.0), StampVerdict::ACCEPT);  // a jump forward is accepted
}

TEST(StampGuard, NonFiniteValuesLeaveItUnchanged) {
  StampGuard g(1.0);
  EXPECT_EQ(g.check(5.0, false), StampVerdict::NOT_FINITE);  // values first: no stamp taken
  EXPECT_FALSE(g.hasStamp());
  EXPECT_EQ(g.check(5.0), StampVerdict::ACCEPT);
  EXPECT_TRUE(badgr_drivers::admitted(StampVerdict::ACCEPT));
  EXPECT_TRUE(badgr_drivers::admitted(StampVerdict::JUMP_BACK));
  EXPECT_FALSE(badgr_drivers::admitted(StampVerdict::OUT_OF_ORDER));
  EXPECT_FALSE(badgr_drivers::admitted(StampVerdict::NOT_FINITE));
}

TEST(StampGuard, NewJumpThresholdKeepsTheNewestStamp) {
  StampGuard g(1.0);
  EXPECT_EQ(g.check(10.0), StampVerdict::ACCEPT);
  g.setJumpBack(0.25);
  EXPECT_DOUBLE_EQ(g.newest(), 10.0);
  EXPECT_EQ(g.check(9.8), StampVerdict::OUT_OF_ORDER);  // 0.2 s back < 0.25
  EXPECT_EQ(g.check(9.75), StampVerdict::JUMP_BACK);    // 0.25 s back >= 0.25
}
