// The paper's reward terms with hand arithmetic.
#include "badgr_planner/critics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace bp = badgr_planner;

namespace {
constexpr float kPi = 3.14159265358979f;

/// One sequence of H = 1 step with the given predictions; goal straight ahead at 10 m.
struct OneStep {
  bp::Predictions p;
  bp::ActionBatch a;
  OneStep(float coll, float bumpy, float x, float y) {
    p.resize(1, 1);
    p.collision(0, 0) = coll;
    p.bumpy(0, 0) = bumpy;
    p.position(0, 0) = x;
    p.position(0, 1) = y;
    a.resize(1, 2);
    a << 0.8f, 0.0f;
  }
};

float reward(const OneStep& s, double alpha_pos, double alpha_bum, Eigen::Vector2f goal = {10.0f, 0.0f}) {
  Eigen::VectorXf r;
  bp::RewardFunction::paper(alpha_pos, alpha_bum).evaluate(s.p, s.a, goal, r);
  return r(0);
}

/// Two sequences of H = 3 without bumpiness at (1, 1) in every step (45 deg off a goal straight ahead):
/// collision 0.1, 0.2, 0.3 and 0, 0, 1.
bp::Predictions threeSteps() {
  bp::Predictions p;
  p.resize(2, 3);
  p.collision << 0.1f, 0.2f, 0.3f, 0.0f, 0.0f, 1.0f;
  p.bumpy.setZero();
  p.position.setConstant(1.0f);
  return p;
}
}  // namespace

TEST(GoalAngleCritic, AngleRange) {
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1, 0, 5, 0), 0.0f, 1e-6);      // same direction
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1, 0, -5, 0), kPi, 1e-6);      // opposite: pi
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1, 0, 0, -2), kPi / 2, 1e-6);  // right angle, unsigned
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1, 1, 0, 3), kPi / 4, 1e-6);   // 45 deg
  // A zero vector (predicted position exactly (0, 0)) has no direction: pi / 2, not 0 ("aimed") nor NaN.
  EXPECT_NEAR(bp::GoalAngleCritic::angle(0, 0, 0, 3), kPi / 2, 1e-6);
  EXPECT_NEAR(bp::GoalAngleCritic::angle(0, 0, -3, 0), kPi / 2, 1e-6);
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1, 0, 0, 0), kPi / 2, 1e-6);  // goal at the robot: the same
  // The smallest non-zero position still has its direction.
  EXPECT_NEAR(bp::GoalAngleCritic::angle(1e-30f, 0, 3, 0), 0.0f, 1e-6);
}

TEST(Critics, StandingStillScoresHalfThePositionTerm) {
  // p_coll 0, position (0, 0), alpha_pos 1: R_pos = 0.5 (pi / 2 / pi), so R = -0.5; a step 0.2 m straight at
  // the goal scores 0, one straight away -1: standing still ranks between them.
  EXPECT_NEAR(reward(OneStep(0.0f, 0.0f, 0, 0), 1.0, 0.0), -0.5f, 1e-6);
  EXPECT_GT(reward(OneStep(0.0f, 0.0f, 0.2f, 0), 1.0, 0.0), reward(OneStep(0.0f, 0.0f, 0, 0), 1.0, 0.0));
  EXPECT_LT(reward(OneStep(0.0f, 0.0f, -0.2f, 0), 1.0, 0.0), reward(OneStep(0.0f, 0.0f, 0, 0), 1.0, 0.0));
}

TEST(Critics, CollisionTerm) {
  // alpha 0: R = -p_coll = -0.3
  EXPECT_NEAR(reward(OneStep(0.3f, 0.9f, 1, 1), 0.0, 0.0), -0.3f, 1e-6);
}

TEST(Critics, PositionTermRange) {
  // No collision, heading at the goal: R_pos = 0; straight away: R_pos = 1; perpendicular: 0.5.
  EXPECT_NEAR(reward(OneStep(0.0f, 0.0f, 1, 0), 1.0, 0.0), 0.0f, 1e-6);
  EXPECT_NEAR(reward(OneStep(0.0f, 0.0f, -1, 0), 1.0, 0.0), -1.0f, 1e-6);
  EXPECT_NEAR(reward(OneStep(0.0f, 0.0f, 0, 1), 1.0, 0.0), -0.5f, 1e-6);
  // alpha_pos 2, p_coll 0.5, 90 deg: R = -(0.5 + 2 (0.5 * 0.5 + 0.5)) = -(0.5 + 1.5) = -2
  EXPECT_NEAR(reward(OneStep(0.5f, 0.0f, 0, 1), 2.0, 0.0), -2.0f, 1e-6);
}

TEST(Critics, BumpyTerm) {
  // p_coll 0.2, p_bum 0.5, alpha_bum 3: R_bum = 0.8 * 0.5 + 0.2 = 0.6; R = -(0.2 + 3 * 0.6) = -2.0
  EXPECT_NEAR(reward(OneStep(0.2f, 0.5f, 1, 0), 0.0, 3.0), -2.0f, 1e-6);
}

TEST(Critics, CollisionDominates) {
  // A sure collision makes every term its maximum: R = -(1 + alpha_pos + alpha_bum) whatever the rest.
  EXPECT_NEAR(reward(OneStep(1.0f, 0.0f, 1, 0), 2.0, 3.0), -6.0f, 1e-6);
  EXPECT_NEAR(reward(OneStep(1.0f, 1.0f, -1, 0), 2.0, 3.0), -6.0f, 1e-6);
  // The worst non-colliding sequence (away from the goal, surely bumpy) scores -(0 + 2 + 3) = -5 > -6.
  EXPECT_GT(reward(OneStep(0.0f, 1.0f, -1, 0), 2.0, 3.0), reward(OneStep(1.0f, 0.0f, 1, 0), 2.0, 3.0));
}

TEST(Critics, SumsOverTheHorizon) {
  const bp::Predictions p = threeSteps();
  const bp::ActionBatch a = bp::ActionBatch::Zero(2, 6);
  Eigen::VectorXf r;
  auto sum00 = bp::RewardFunction::paper(0.0, 0.0);
  sum00.setHorizonReduction(bp::HorizonReduction::kSum);
  sum00.evaluate(p, a, Eigen::Vector2f(5, 0), r);
  EXPECT_NEAR(r(0), -0.6f, 1e-6);  // -(0.1 + 0.2 + 0.3)
  EXPECT_NEAR(r(1), -1.0f, 1e-6);
  auto sum10 = bp::RewardFunction::paper(1.0, 0.0);
  sum10.setHorizonReduction(bp::HorizonReduction::kSum);
  sum10.evaluate(p, a, Eigen::Vector2f(5, 0), r);
  // sequence 1: coll (0, 0, 1) + pos (0.25, 0.25, 1) = 2.5
  EXPECT_NEAR(r(1), -2.5f, 1e-6);
}

TEST(Critics, MeanReductionAveragesOverTheHorizon) {
  // The released code's reduction (the default): the same costs as SumsOverTheHorizon divided by H = 3.
  const bp::Predictions p = threeSteps();
  const bp::ActionBatch a = bp::ActionBatch::Zero(2, 6);
  Eigen::VectorXf r;
  auto reward = bp::RewardFunction::paper(1.0, 0.0);
  EXPECT_EQ(reward.horizonReduction(), bp::HorizonReduction::kMean);
  reward.evaluate(p, a, Eigen::Vector2f(5, 0), r);
  // sequence 0: coll 0.6 + pos ((0.9 * 0.25 + 0.1) + (0.8 * 0.25 + 0.2) + (0.7 * 0.25 + 0.3))
  // = 0.6 + 1.2 = 1.8; / 3 = 0.6. sequence 1: 2.5 / 3 = 0.8333.
  EXPECT_NEAR(r(0), -0.6f, 1e-6);
  EXPECT_NEAR(r(1), -2.5f / 3.0f, 1e-6);
  EXPECT_EQ(bp::horizonReductionFromString("sum"), bp::HorizonReduction::kSum);
  EXPECT_EQ(bp::horizonReductionFromString("mean"), bp::HorizonReduction::kMean);
  EXPECT_THROW(bp::horizonReductionFromString("average"), std::invalid_argument);
}

TEST(Critics, OptionalActionTermsOffByDefaultAndHandArithmetic) {
  bp::Predictions p;
  p.resize(1, 2);
  p.collision.setZero();
  p.bumpy.setZero();
  p.position << 1, 0, 2, 0;
  bp::ActionBatch a(1, 4);
  a << 0.8f, 0.5f, 0.8f, -0.5f;
  Eigen::VectorXf r;
  bp::RewardFunction::paper(1.0, 1.0).evaluate(p, a, Eigen::Vector2f(5, 0), r);
  EXPECT_NEAR(r(0), 0.0f, 1e-6);
  // magnitude: (0.5^2 + 0.5^2) = 0.5; smoothness: ((-0.5 - 0.5) / 2)^2 = 0.25 (range 2 rad/s); summed
  auto with_terms = bp::RewardFunction::paper(1.0, 1.0, 2.0, 4.0);
  with_terms.setHorizonReduction(bp::HorizonReduction::kSum);
  with_terms.evaluate(p, a, Eigen::Vector2f(5, 0), r);
  EXPECT_NEAR(r(0), -(2.0f * 0.5f + 4.0f * 0.25f), 1e-6);
  // averaged over H = 2: -(1 + 1) / 2 = -1
  with_terms.setHorizonReduction(bp::HorizonReduction::kMean);
  with_terms.evaluate(p, a, Eigen::Vector2f(5, 0), r);
  EXPECT_NEAR(r(0), -1.0f, 1e-6);
}

TEST(Critics, RejectsMismatchedSizes) {
  bp::Predictions p;
  p.resize(2, 3);
  bp::ActionBatch a = bp::ActionBatch::Zero(3, 6);
  Eigen::VectorXf r;
  EXPECT_THROW(bp::RewardFunction::paper(1, 1).evaluate(p, a, Eigen::Vector2f(1, 0), r),
               std::invalid_argument);
}
