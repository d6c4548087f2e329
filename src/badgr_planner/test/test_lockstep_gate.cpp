// Lockstep gate: the planner answers a tick once it holds every input the tick names.
#include "badgr_planner/lockstep_gate.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bp = badgr_planner;
using Tick = bp::LockstepGate::Tick;

namespace {
// The sim's schedule at the period ending 0.5 s: camera 10 Hz (0.5), odometry 50 Hz (0.5), GPS 5 Hz (0.4)
bp::LockstepGate gate() { return bp::LockstepGate({"camera", "odometry", "gps"}); }
const std::map<std::string, double> kAtHalf{{"camera", 0.5}, {"odometry", 0.5}, {"gps", 0.4}};
}  // namespace

TEST(LockstepGate, WaitsForEveryNamedInput) {
  auto g = gate();
  g.received("camera", 0.4);
  g.received("odometry", 0.48);
  g.received("gps", 0.4);
  EXPECT_EQ(g.tick(0.5, kAtHalf), Tick::kNew);
  EXPECT_FALSE(g.take());  // camera 0.4 < 0.5 and odometry 0.48 < 0.5: still on their way
  EXPECT_EQ(g.missing(), (std::vector<std::string>{"camera", "odometry"}));
  g.received("odometry", 0.5);
  g.received("camera", 0.5);  // the last one in: now the tick can be answered
  auto t = g.take();
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 0.5);
  EXPECT_FALSE(g.take());  // answered once
}

TEST(LockstepGate, InputsBeforeTheTick) {
  auto g = gate();
  for (const auto& [name, stamp] : kAtHalf) g.received(name, stamp);
  EXPECT_FALSE(g.take());  // no tick yet
  g.tick(0.5, kAtHalf);
  EXPECT_TRUE(g.take());
}

TEST(LockstepGate, NothingPublishedIsNotWaitedFor) {
  auto g = gate();
  // the first tick, at 0 s: the sim has published nothing yet (0 = none), and an unknown input is ignored
  EXPECT_EQ(g.tick(0.0, {{"camera", 0.0}, {"odometry", 0.0}, {"gps", 0.0}, {"scan", 0.3}}), Tick::kNew);
  EXPECT_TRUE(g.missing().empty());
  EXPECT_TRUE(g.take());
}

TEST(LockstepGate, RepeatedAndOldTicks) {
  auto g = gate();
  g.tick(0.0, {});
  ASSERT_TRUE(g.take());
  EXPECT_EQ(g.tick(0.0, {}), Tick::kRepeat);  // the sim repeats 0 s until it hears the answer
  EXPECT_FALSE(g.take());                     // a repeat is answered with the last command, not planned
  for (const auto& [name, stamp] : kAtHalf) g.received(name, stamp);
  EXPECT_EQ(g.tick(0.5, kAtHalf), Tick::kNew);
  ASSERT_TRUE(g.take());
  EXPECT_EQ(g.tick(0.25, kAtHalf), Tick::kOld);  // older than the last answer
  EXPECT_FALSE(g.take());
}

TEST(LockstepGate, OlderMessagesDoNotRewindAnInput) {
  auto g = gate();
  g.received("gps", 0.4);
  g.received("gps", 0.2);  // never happens on one connection; the newest stamp counts anyway
  g.received("camera", 0.5);
  g.received("odometry", 0.5);
  g.tick(0.5, kAtHalf);
  EXPECT_TRUE(g.take());
}
