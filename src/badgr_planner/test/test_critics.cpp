// The paper's reward terms with hand arithmetic.
#include "badgr_planner/critics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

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

/// The goal term's shape: the released code's sigmoid form with that centre and scale.
bp::GoalAngleShape sigmoidShape(double center = 0.4, double scale = 100.0) {
  bp::GoalAngleShape g;
  g.form = bp::GoalAngleForm::kSigmoidForm;
  g.sigmoid_center = center;
  g.sigmoid_scale = scale;
  return g;
}

/// R of one step with alpha_pos 1, alpha_bum 0 and the goal term of that shape (through the settings, as the
/// node builds it); goal straight ahead at 10 m.
float shapedReward(const OneStep& s, const bp::GoalAngleShape& shape) {
  bp::RewardSettings settings;
  settings.alpha_bumpy = 0.0;
  settings.goal_angle = shape;
  Eigen::VectorXf r;
  bp::RewardFunction::fromSettings(settings, 1.0, 2.0).evaluate(s.p, s.a, Eigen::Vector2f(10.0f, 0.0f), r);
  return r(0);
}

/// One step 2 m out at deg degrees off the goal (straight ahead), with that collision probability.
OneStep atDegrees(double deg, float coll = 0.0f) {
  const double rad = deg * 3.14159265358979323846 / 180.0;
  return OneStep(coll, 0.0f, static_cast<float>(2.0 * std::cos(rad)),
                 static_cast<float>(2.0 * std::sin(rad)));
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

TEST(GoalAngleCritic, DefaultIsTheLinearForm) {
  // The defaults: linear (today's numbers), with the sigmoid's centre 0.4 and scale 100 ready for a switch.
  const bp::GoalAngleShape g;
  EXPECT_EQ(g.form, bp::GoalAngleForm::kLinearForm);
  EXPECT_DOUBLE_EQ(g.sigmoid_center, 0.4);
  EXPECT_DOUBLE_EQ(g.sigmoid_scale, 100.0);
  EXPECT_EQ(bp::RewardSettings().goal_angle.form, bp::GoalAngleForm::kLinearForm);
  // Linear through the settings equals paper(): 45 deg costs 0.25, 90 deg 0.5, 180 deg 1.
  EXPECT_NEAR(shapedReward(atDegrees(45.0), g), -0.25f, 1e-6);
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 0, 2), g), -0.5f, 1e-6);
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, -2, 0), g), -1.0f, 1e-6);
  EXPECT_EQ(shapedReward(atDegrees(45.0), g), reward(atDegrees(45.0), 1.0, 0.0));
}

TEST(GoalAngleCritic, SigmoidFormHandArithmetic) {
  // The released code's goal term, R_pos = sigmoid(100 (angle / pi - 0.4)) with p_coll 0 (H = 1, alpha_pos 1,
  // alpha_bum 0, so R = -R_pos), by hand with sigmoid(x) = 1 / (1 + e^-x):
  //   0 deg:   a = 0,    x = -40: 1 / (1 + e^40) = 4.25e-18 (0 to float precision)
  //   45 deg:  a = 0.25, x = -15: 1 / (1 + e^15) = 1 / 3269018 = 3.059e-7
  //   60 deg:  a = 1/3,  x = -6.667: 1 / (1 + e^6.667) = 1 / (1 + 785.8) = 1.271e-3 (linear: 0.333)
  //   72 deg:  a = 0.4,  x = 0: 0.5, the step
  //   90 deg:  a = 0.5,  x = 10: 1 / (1 + e^-10) = 1 / (1 + 4.540e-5) = 0.9999546
  //   180 deg: a = 1,    x = 60: 1 / (1 + 8.8e-27) = 1 (in float)
  const bp::GoalAngleShape g = sigmoidShape();
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 2, 0), g), 0.0f, 1e-9);
  EXPECT_NEAR(shapedReward(atDegrees(45.0), g), -3.059e-7f, 1e-9);
  EXPECT_NEAR(shapedReward(atDegrees(60.0), g), -1.271e-3f, 1e-7);
  // 72 deg through float cos/sin/atan2: a within ~1e-7 of 0.4, x within ~1e-5 of 0, R_pos within 3e-6 of 0.5
  EXPECT_NEAR(shapedReward(atDegrees(72.0), g), -0.5f, 1e-5);
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 0, 2), g), -0.9999546f, 1e-6);
  EXPECT_FLOAT_EQ(shapedReward(OneStep(0.0f, 0.0f, -2, 0), g), -1.0f);
  // Gated by the collision as the linear term: p_coll 0.5 at 90 deg, R = -(0.5 + (0.5 * 0.9999546 + 0.5))
  // = -1.4999773.
  EXPECT_NEAR(shapedReward(OneStep(0.5f, 0.0f, 0, 2), g), -1.4999773f, 1e-6);
  // Standing still (position (0, 0): scored as 90 deg, a = 0.5) costs as much as 90 deg: 0.9999546.
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 0, 0), g), -0.9999546f, 1e-6);
  // The released code's default centre 0.6 (108 deg): 90 deg, x = 100 (0.5 - 0.6) = -10, 1 / (1 + e^10)
  // = 4.540e-5; 108 deg the step, 0.5.
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 0, 2), sigmoidShape(0.6)), -4.540e-5f, 1e-8);
  EXPECT_NEAR(shapedReward(atDegrees(108.0), sigmoidShape(0.6)), -0.5f, 1e-5);
  // A gentler scale: 10 at centre 0.4, 90 deg: x = 1, 1 / (1 + e^-1) = 1 / 1.3678794 = 0.7310586.
  EXPECT_NEAR(shapedReward(OneStep(0.0f, 0.0f, 0, 2), sigmoidShape(0.4, 10.0)), -0.7310586f, 1e-6);
  // The extremes of the accepted range saturate to 0 or 1, never NaN: centre 1, scale 1000 at 0 deg
  // (x = -1000, e^1000 overflows to inf: 1 / inf = 0) and centre 0 at 180 deg (x = 1000: 1).
  EXPECT_EQ(shapedReward(OneStep(0.0f, 0.0f, 2, 0), sigmoidShape(1.0, 1000.0)), 0.0f);
  EXPECT_EQ(shapedReward(OneStep(0.0f, 0.0f, -2, 0), sigmoidShape(0.0, 1000.0)), -1.0f);
}

TEST(GoalAngleCritic, SigmoidFormIsPerStepOverTheHorizon) {
  // threeSteps() at 45 deg in every step, sigmoid form (centre 0.4, scale 100): R_pos per step is
  // (1 - p_coll) 3.059e-7 + p_coll, so nearly p_coll. Mean over H = 3:
  //   sequence 0: coll 0.6 + pos (0.6 + 2.4 * 3.059e-7) = 1.2000007; / 3 = 0.4000002 (linear: 0.6)
  //   sequence 1: coll 1 + pos (1 + 2 * 3.059e-7) = 2.0000006; / 3 = 0.6666669 (linear: 0.8333)
  const bp::Predictions p = threeSteps();
  const bp::ActionBatch a = bp::ActionBatch::Zero(2, 6);
  bp::RewardSettings settings;
  settings.alpha_bumpy = 0.0;
  settings.goal_angle = sigmoidShape();
  Eigen::VectorXf r;
  bp::RewardFunction::fromSettings(settings, 1.0, 2.0).evaluate(p, a, Eigen::Vector2f(5, 0), r);
  EXPECT_NEAR(r(0), -0.4000002f, 1e-6);
  EXPECT_NEAR(r(1), -0.6666669f, 1e-6);
}

TEST(GoalAngleCritic, RefusesABadShapeAndKeepsItsOwn) {
  EXPECT_EQ(bp::goalAngleFormFromString("linear"), bp::GoalAngleForm::kLinearForm);
  EXPECT_EQ(bp::goalAngleFormFromString("sigmoid"), bp::GoalAngleForm::kSigmoidForm);
  EXPECT_EQ(bp::toString(bp::GoalAngleForm::kSigmoidForm), "sigmoid");
  EXPECT_EQ(bp::toString(bp::GoalAngleForm::kLinearForm), "linear");
  try {
    bp::goalAngleFormFromString("step");
    ADD_FAILURE() << "goal_angle_form 'step' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "goal_angle_form must be 'linear' or 'sigmoid' (got 'step')");
  }
  EXPECT_THROW(
      {
        bp::GoalAngleCritic refused(1.0, sigmoidShape(-0.1));
        (void)refused;
      },
      std::invalid_argument);
  bp::GoalAngleCritic critic(1.0, sigmoidShape(0.6, 50.0));
  EXPECT_THROW(critic.setShape(sigmoidShape(0.4, 0.5)), std::invalid_argument);  // scale below 1
  EXPECT_THROW(critic.setShape(sigmoidShape(std::nan(""), 100.0)), std::invalid_argument);
  // The refused shapes changed nothing: centre 0.6, scale 50 still.
  EXPECT_EQ(critic.shape().form, bp::GoalAngleForm::kSigmoidForm);
  EXPECT_DOUBLE_EQ(critic.shape().sigmoid_center, 0.6);
  EXPECT_DOUBLE_EQ(critic.shape().sigmoid_scale, 50.0);
  critic.setShape(bp::GoalAngleShape());
  EXPECT_EQ(critic.shape().form, bp::GoalAngleForm::kLinearForm);
}
