// Optimizer of BADGR's Algorithm 2: sampling filter, clipping, warm-start shift, weighted update.
#include "badgr_planner/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace bp = badgr_planner;

namespace {
bp::OptimizerSettings small(int n, int h) {
  bp::OptimizerSettings s;
  s.num_samples = n;
  s.horizon = h;
  return s;
}

/// Two one-step sequences at 0.8 m/s: turning left (+1 rad/s) and right (-1 rad/s).
bp::ActionBatch leftAndRight() {
  bp::ActionBatch a(2, 2);
  a << 0.8, 1.0, 0.8, -1.0;
  return a;
}

/// The rewards of the two leftAndRight() sequences.
Eigen::VectorXf rewards(float left, float right) {
  Eigen::VectorXf r(2);
  r << left, right;
  return r;
}
}  // namespace

TEST(OptimizerSettings, DefaultsArePapers) {
  bp::OptimizerSettings s;
  EXPECT_EQ(s.num_samples, 4096);
  EXPECT_EQ(s.horizon, 8);
  EXPECT_DOUBLE_EQ(s.sigma, 1.0);
  EXPECT_DOUBLE_EQ(s.beta, 0.6);
  EXPECT_DOUBLE_EQ(s.gamma, 50.0);
  EXPECT_FALSE(s.planned[bp::kLinear]);
  EXPECT_TRUE(s.planned[bp::kAngular]);
  EXPECT_DOUBLE_EQ(s.fixed_action[bp::kLinear], 0.8);
  EXPECT_EQ(s.constant_samples, 0);  // the paper: every sample drawn around the running estimate
  EXPECT_NO_THROW(s.validate());
}

TEST(OptimizerSettings, RejectsBadValues) {
  auto s = small(4, 3);
  s.beta = 1.5;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = small(4, 3);
  s.gamma = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  // gamma that overflows float32 (or anything non-finite) is refused at validation.
  for (double g : {1e39, HUGE_VAL, std::nan(""), -1.0, 1e6 * 1.0000001}) {
    s = small(4, 3);
    s.gamma = g;
    EXPECT_THROW(s.validate(), std::invalid_argument) << g;
  }
  s = small(4, 3);
  s.gamma = 1e6;  // the largest accepted
  EXPECT_NO_THROW(s.validate());
  s = small(0, 3);
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = small(4, 3);
  s.fixed_action[bp::kLinear] = 2.0;  // outside [0.75, 1.25]
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = small(4, 3);
  s.planned = {{false, false}};
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = small(4, 3);
  s.sigma = std::nan("");
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = small(4, 3);
  s.dt_s = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW(bp::filterInitFromString("zeros"), std::invalid_argument);
}

TEST(Optimizer, FilterMatchesHandArithmetic) {
  // N = 1, H = 3, angular planned, half range 1 so eps is in rad/s; beta 0.6; a~_{-1} = 0.
  auto s = small(1, 3);
  bp::Optimizer opt(s);
  bp::ActionSequence mean(3, 2);
  mean << 0.8, 0.0, 0.8, 0.5, 0.8, -0.5;  // a^_0 = 0, a^_1 = 0.5, a^_2 = -0.5 (angular)
  opt.setMean(mean);
  bp::RowMatrixXf eps = bp::RowMatrixXf::Zero(1, 6);
  eps(0, 1) = 0.1;   // eps_0
  eps(0, 3) = -0.2;  // eps_1
  eps(0, 5) = 0.3;   // eps_2
  bp::ActionBatch a;
  opt.sample(eps, a);
  // shifted mean m = (a^_1, a^_2, a^_2) = (0.5, -0.5, -0.5)
  // a~_0 = 0.6 (0.5 + 0.1) + 0.4 * 0          = 0.36
  // a~_1 = 0.6 (-0.5 - 0.2) + 0.4 * 0.36      = -0.42 + 0.144 = -0.276
  // a~_2 = 0.6 (-0.5 + 0.3) + 0.4 * (-0.276)  = -0.12 - 0.1104 = -0.2304
  EXPECT_NEAR(a(0, 1), 0.36f, 1e-6);
  EXPECT_NEAR(a(0, 3), -0.276f, 1e-6);
  EXPECT_NEAR(a(0, 5), -0.2304f, 1e-6);
  // linear not planned: fixed 0.8 m/s everywhere, whatever eps says
  for (int h = 0; h < 3; ++h) EXPECT_FLOAT_EQ(a(0, 2 * h), 0.8f);
}

TEST(Optimizer, FilterInitPreviousUsesRunningFirstAction) {
  auto s = small(1, 2);
  s.filter_init = bp::FilterInit::kPrevious;
  bp::Optimizer opt(s);
  bp::ActionSequence mean(2, 2);
  mean << 0.8, 0.5, 0.8, 0.2;
  opt.setMean(mean);
  bp::RowMatrixXf eps = bp::RowMatrixXf::Zero(1, 4);
  bp::ActionBatch a;
  opt.sample(eps, a);
  // a~_0 = 0.6 * 0.2 + 0.4 * 0.5 (a^_0 before the shift) = 0.32
  EXPECT_NEAR(a(0, 1), 0.32f, 1e-6);
}

TEST(Optimizer, SigmaScalesWithHalfRange) {
  // Plan linear too: half range (1.25 - 0.75) / 2 = 0.25 m/s. beta 1 removes the filter.
  auto s = small(1, 1);
  s.planned = {{true, true}};
  s.beta = 1.0;
  s.sigma = 2.0;
  bp::Optimizer opt(s);  // mean reset to the range centres (1.0 m/s, 0 rad/s)
  bp::RowMatrixXf eps(1, 2);
  eps << 0.1, 0.2;
  bp::ActionBatch a;
  opt.sample(eps, a);
  EXPECT_NEAR(a(0, 0), 1.0f + 2.0f * 0.25f * 0.1f, 1e-6);  // 1.05 m/s
  EXPECT_NEAR(a(0, 1), 2.0f * 1.0f * 0.2f, 1e-6);          // 0.4 rad/s
}

TEST(Optimizer, ClipsToLimits) {
  auto s = small(2, 2);
  s.beta = 1.0;
  bp::Optimizer opt(s);
  bp::RowMatrixXf eps = bp::RowMatrixXf::Zero(2, 4);
  eps(0, 1) = 5.0f;   // +5 rad/s -> clipped to 1
  eps(1, 3) = -7.0f;  // -7 rad/s -> clipped to -1
  bp::ActionBatch a;
  opt.sample(eps, a);
  EXPECT_FLOAT_EQ(a(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(a(1, 3), -1.0f);
  EXPECT_FLOAT_EQ(a(0, 3), 0.0f);
}

TEST(Optimizer, FilterRecursesOnUnclippedSample) {
  // The paper writes the filter before clipping: a~_1 uses the unclipped a~_0.
  auto s = small(1, 2);
  bp::Optimizer opt(s);  // mean 0
  bp::RowMatrixXf eps = bp::RowMatrixXf::Zero(1, 4);
  eps(0, 1) = 5.0f;
  bp::ActionBatch a;
  opt.sample(eps, a);
  // a~_0 = 0.6 * 5 = 3 -> clipped 1; a~_1 = 0.6 * 0 + 0.4 * 3 = 1.2 -> clipped 1 (from 0.4 * 1 = 0.4 if
  // clipped first)
  EXPECT_FLOAT_EQ(a(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(a(0, 3), 1.0f);
}

TEST(Optimizer, WarmStartShift) {
  auto s = small(1, 4);
  bp::Optimizer opt(s);
  bp::ActionSequence mean(4, 2);
  mean << 0.8, 0.1, 0.8, 0.2, 0.8, 0.3, 0.8, 0.4;
  opt.setMean(mean);
  const bp::ActionSequence m = opt.shiftedMean();
  // (a^_1, a^_2, a^_3, a^_3)
  EXPECT_FLOAT_EQ(m(0, 1), 0.2f);
  EXPECT_FLOAT_EQ(m(1, 1), 0.3f);
  EXPECT_FLOAT_EQ(m(2, 1), 0.4f);
  EXPECT_FLOAT_EQ(m(3, 1), 0.4f);
  // beta = 1, eps = 0: the samples are the shifted mean itself.
  auto s1 = s;
  s1.beta = 1.0;
  bp::Optimizer opt1(s1);
  opt1.setMean(mean);
  bp::ActionBatch a;
  opt1.sample(bp::RowMatrixXf::Zero(1, 8), a);
  EXPECT_FLOAT_EQ(a(0, 1), 0.2f);
  EXPECT_FLOAT_EQ(a(0, 7), 0.4f);
}

TEST(Optimizer, WarmStartShiftsByTheElapsedTime) {
  auto s = small(1, 4);  // dt 0.25 s
  bp::Optimizer opt(s);
  bp::ActionSequence mean(4, 2);
  mean << 0.8, 0.1, 0.8, 0.2, 0.8, 0.3, 0.8, 0.4;
  opt.setMean(mean);
  EXPECT_DOUBLE_EQ(opt.shiftSteps(), 1.0);  // default: one step, as at 4 Hz
  // 4 Hz: 0.25 s / 0.25 s = 1 step, exactly the one-step shift (a^_1, a^_2, a^_3, a^_3).
  opt.setElapsed(0.25);
  bp::ActionSequence m = opt.shiftedMean();
  EXPECT_EQ(m(0, 1), 0.2f);
  EXPECT_EQ(m(1, 1), 0.3f);
  EXPECT_EQ(m(2, 1), 0.4f);
  EXPECT_EQ(m(3, 1), 0.4f);
  // 10 Hz: 0.1 s / 0.25 s = 0.4 steps: m_h = 0.6 a^_h + 0.4 a^_{h+1}, the last held:
  // m_0 = 0.6 * 0.1 + 0.4 * 0.2 = 0.14; m_1 = 0.24; m_2 = 0.34; m_3 = a^_3 = 0.4.
  opt.setElapsed(0.1);
  EXPECT_NEAR(opt.shiftSteps(), 0.4, 1e-12);
  m = opt.shiftedMean();
  EXPECT_NEAR(m(0, 1), 0.14f, 1e-6);
  EXPECT_NEAR(m(1, 1), 0.24f, 1e-6);
  EXPECT_NEAR(m(2, 1), 0.34f, 1e-6);
  EXPECT_NEAR(m(3, 1), 0.4f, 1e-6);
  EXPECT_NEAR(m(0, 0), 0.8f, 1e-6);  // unplanned linear velocity stays 0.8
  // Ten 10 Hz steps cover 1 s = 4 model steps, as four 4 Hz steps do: the plan runs at the speed of time.
  // 2.5 steps (a late call, 0.625 s): m_0 = 0.5 a^_2 + 0.5 a^_3 = 0.35, then held at 0.4.
  opt.setElapsed(0.625);
  m = opt.shiftedMean();
  EXPECT_NEAR(m(0, 1), 0.35f, 1e-6);
  EXPECT_NEAR(m(1, 1), 0.4f, 1e-6);
  // No time passed: no shift. Longer than the horizon: everything holds the last value.
  opt.setElapsed(0.0);
  EXPECT_EQ(opt.shiftedMean()(0, 1), 0.1f);
  opt.setElapsed(10.0);
  EXPECT_DOUBLE_EQ(opt.shiftSteps(), 4.0);
  EXPECT_EQ(opt.shiftedMean()(0, 1), 0.4f);
  EXPECT_THROW(opt.setElapsed(-0.1), std::invalid_argument);
  EXPECT_THROW(opt.setElapsed(std::nan("")), std::invalid_argument);
}

TEST(Optimizer, TenHertzPlanAdvancesWithTime) {
  // A running plan that ramps 0.1 rad/s per model step (a^_h = 0.1 h), beta 1 and no noise so the samples
  // are the shifted mean: after 5 steps at 10 Hz (0.5 s = 2 model steps) the first action is a^(2) = 0.2,
  // where the old one-step-per-call shift would have reached a^(5) = 0.5 (2.5x faster than time).
  auto s = small(1, 8);
  s.beta = 1.0;
  bp::Optimizer opt(s);
  bp::ActionSequence mean(8, 2);
  for (int h = 0; h < 8; ++h) mean.row(h) << 0.8f, 0.1f * h;
  opt.setMean(mean);
  bp::ActionBatch a;
  Eigen::VectorXf r = Eigen::VectorXf::Zero(1);
  for (int k = 0; k < 5; ++k) {
    opt.setElapsed(0.1);
    opt.sample(bp::RowMatrixXf::Zero(1, 16), a);
    opt.update(a, r);  // one sample: the running estimate is that sample
  }
  EXPECT_NEAR(opt.mean()(0, 1), 0.2f, 1e-5);
  // Steps h whose shifted times stayed inside the ramp are a^(h + 2) = 0.1 (h + 2): 0.3, 0.4; the tail
  // blends with the held last value 0.7 (step 7 stays 0.7).
  EXPECT_NEAR(opt.mean()(1, 1), 0.3f, 1e-5);
  EXPECT_NEAR(opt.mean()(2, 1), 0.4f, 1e-5);
  EXPECT_NEAR(opt.mean()(7, 1), 0.7f, 1e-5);
}

TEST(Optimizer, RewardWeightedUpdate) {
  auto s = small(2, 1);
  s.gamma = 1.0;
  bp::Optimizer opt(s);
  // weights exp(ln 3) : exp(0) = 3 : 1 -> 0.75, 0.25
  const int best = opt.update(leftAndRight(), rewards(std::log(3.0f), 0.0f));
  EXPECT_EQ(best, 0);
  EXPECT_NEAR(opt.weights()(0), 0.75f, 1e-6);
  // a^ = 0.75 * 1 + 0.25 * (-1) = 0.5
  EXPECT_NEAR(opt.mean()(0, 1), 0.5f, 1e-6);
  EXPECT_NEAR(opt.mean()(0, 0), 0.8f, 1e-6);
  // ESS = (sum w)^2 / sum w^2 = 1 / (0.75^2 + 0.25^2) = 1 / 0.625 = 1.6
  EXPECT_NEAR(opt.effectiveSampleSize(), 1.6, 1e-5);
}

TEST(Optimizer, MeanReductionSoftensTheWeightsByH) {
  // Two sequences whose summed costs over H = 8 differ by 0.08 (rewards -0.00 and -0.08): gamma 50 on the
  // sum gives weights 1 : exp(-4) = 1 : 0.0183, ESS = (1.0183)^2 / (1 + 0.000335) = 1.0366; on the mean
  // (costs / 8: -0 and -0.01) 1 : exp(-0.5) = 1 : 0.6065, ESS = 1.6065^2 / (1 + 0.3679) = 1.8868.
  bp::Optimizer opt(small(2, 1));
  opt.update(leftAndRight(), rewards(0.0f, -0.08f));
  EXPECT_NEAR(opt.effectiveSampleSize(), 1.0366, 1e-3);
  opt.update(leftAndRight(), rewards(0.0f, -0.01f));
  EXPECT_NEAR(opt.effectiveSampleSize(), 1.8868, 1e-3);
}

TEST(Optimizer, UpdateIsStableForHugeRewards) {
  // Without subtracting max R, exp(50 * 1000) overflows to inf and the mean is NaN.
  bp::Optimizer opt(small(2, 1));
  const bp::ActionBatch a = leftAndRight();
  opt.update(a, rewards(1000.0f, 1000.0f));
  EXPECT_NEAR(opt.mean()(0, 1), 0.0f, 1e-6);  // equal weights
  opt.update(a, rewards(-1000.0f, -1000.1f));  // weights 1 : exp(-5) = 1 : 0.0067
  // (1 - e^-5) / (1 + e^-5) = 0.98661; float spacing at 1000 is 6e-5, so the gap is 0.09998, not 0.1.
  EXPECT_NEAR(opt.mean()(0, 1), (1.0f - std::exp(-5.0f)) / (1.0f + std::exp(-5.0f)), 1e-4);
  EXPECT_THROW(opt.update(a, rewards(std::nanf(""), 0.0f)), std::invalid_argument);
}

TEST(Optimizer, LargestGammaGivesAFinitePlan) {
  // gamma 1e6 (the largest accepted) with reward gaps of 1e-4: exp(-100) = 3.7e-44 underflows float but
  // not double; the plan is the best sample's within 1e-40 and finite, no fallback needed.
  auto s = small(3, 1);
  s.gamma = 1e6;
  bp::Optimizer opt(s);
  bp::ActionBatch a(3, 2);
  a << 0.8, 0.3, 0.8, -1.0, 0.8, 1.0;
  Eigen::VectorXf r(3);
  r << -2.0f, -2.0001f, -2.5f;
  EXPECT_EQ(opt.update(a, r), 0);
  EXPECT_FALSE(opt.weightsFellBack());
  EXPECT_TRUE(opt.mean().allFinite());
  EXPECT_NEAR(opt.mean()(0, 1), 0.3f, 1e-6);
  EXPECT_NEAR(opt.effectiveSampleSize(), 1.0, 1e-9);
}

TEST(Optimizer, UnusableWeightsFallBackToTheBestSample) {
  // gamma = inf (refused by validate(), so called directly): inf * 0 = NaN for the best sample, every weight
  // NaN: the weights fall back to one-hot on the best sample.
  Eigen::VectorXf r(3);
  r << -1.0f, -0.5f, -3.0f;
  Eigen::VectorXd w;
  Eigen::Index best = -1;
  EXPECT_FALSE(bp::rewardWeights(r, HUGE_VAL, w, &best));
  EXPECT_EQ(best, 1);
  EXPECT_DOUBLE_EQ(w(0), 0.0);
  EXPECT_DOUBLE_EQ(w(1), 1.0);
  EXPECT_DOUBLE_EQ(w(2), 0.0);
  // A finite gamma: weights 1 / (1 + e^-0.5 + e^-2.5) for the best = 1 / 1.6886 = 0.5922.
  EXPECT_TRUE(bp::rewardWeights(r, 1.0, w, &best));
  EXPECT_NEAR(w(1), 1.0 / (1.0 + std::exp(-0.5) + std::exp(-2.5)), 1e-12);
  EXPECT_NEAR(w.sum(), 1.0, 1e-12);
}

TEST(Optimizer, NoiseHasUnitVarianceOnPlannedDimsOnly) {
  auto s = small(4096, 8);
  bp::Optimizer opt(s);
  opt.seed(7);
  bp::RowMatrixXf eps;
  opt.drawNoise(eps);
  double sum = 0.0, sq = 0.0;
  for (int n = 0; n < 4096; ++n)
    for (int h = 0; h < 8; ++h) {
      EXPECT_EQ(eps(n, 2 * h), 0.0f);
      sum += eps(n, 2 * h + 1);
      sq += eps(n, 2 * h + 1) * eps(n, 2 * h + 1);
    }
  const double m = sum / 32768.0, var = sq / 32768.0 - m * m;
  // std error of the mean 1/sqrt(32768) = 0.0055; of the variance ~ sqrt(2/32768) = 0.0078
  EXPECT_NEAR(m, 0.0, 0.03);
  EXPECT_NEAR(var, 1.0, 0.04);
}

TEST(Optimizer, ConvergesOnAQuadraticReward) {
  // R = -sum_h (a_h - 0.3)^2: repeated steps must move the running estimate to 0.3 rad/s.
  auto s = small(512, 4);
  s.sigma = 0.3;
  bp::Optimizer opt(s);
  opt.seed(1);
  bp::RowMatrixXf eps;
  bp::ActionBatch a;
  Eigen::VectorXf r(512);
  for (int it = 0; it < 40; ++it) {
    opt.drawNoise(eps);
    opt.sample(eps, a);
    for (int n = 0; n < 512; ++n) {
      r(n) = 0.0f;
      for (int h = 0; h < 4; ++h) r(n) -= (a(n, 2 * h + 1) - 0.3f) * (a(n, 2 * h + 1) - 0.3f);
    }
    opt.update(a, r);
  }
  EXPECT_NEAR(opt.mean()(0, 1), 0.3f, 0.05f);
}

TEST(Optimizer, UseBestSampleTakesTheArgmax) {
  // Same data as RewardWeightedUpdate: the weighted mean is 0.5, the best sample's action 1.0.
  auto s = small(2, 1);
  s.gamma = 1.0;
  s.use_best_sample = true;
  bp::Optimizer opt(s);
  EXPECT_EQ(opt.update(leftAndRight(), rewards(std::log(3.0f), 0.0f)), 0);
  EXPECT_FLOAT_EQ(opt.mean()(0, 1), 1.0f);
}

TEST(Optimizer, ConstantSamplesSpanTheYawRangeAndLeaveTheOthers) {
  auto s = small(8, 3);
  bp::Optimizer plain(s);
  s.constant_samples = 5;
  bp::Optimizer with(s);
  bp::RowMatrixXf eps;
  plain.drawNoise(eps);
  bp::ActionBatch a0, a1;
  plain.sample(eps, a0);
  with.sample(eps, a1);
  // rows 0-2: the same draws as without; rows 3-7: -1, -0.5, 0, 0.5, 1 rad/s at every step, 0.8 m/s fixed
  EXPECT_TRUE(a1.topRows(3).isApprox(a0.topRows(3), 0.0f));
  const float w[5] = {-1.0f, -0.5f, 0.0f, 0.5f, 1.0f};
  for (int k = 0; k < 5; ++k)
    for (int h = 0; h < 3; ++h) {
      EXPECT_FLOAT_EQ(a1(3 + k, 2 * h + bp::kAngular), w[k]);
      EXPECT_FLOAT_EQ(a1(3 + k, 2 * h + bp::kLinear), 0.8f);
    }
  // both dims planned: the yaw rate still sweeps, the linear velocity sits at the centre of its range
  s.planned = {{true, true}};
  s.constant_samples = 1;
  bp::Optimizer both(s);
  both.drawNoise(eps);
  both.sample(eps, a1);
  EXPECT_FLOAT_EQ(a1(7, bp::kLinear), 1.0f);   // (0.75 + 1.25) / 2
  EXPECT_FLOAT_EQ(a1(7, bp::kAngular), 0.0f);  // one constant sample: the centre
  s.constant_samples = 9;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.constant_samples = -1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(Optimizer, ConstantSamplesFindTheTurnTheNoiseMisses) {
  // The running estimate turns hard left (+1 rad/s), the reward wants hard right: -sum_h (w_h + 1)^2. With
  // sigma 0.05 the 64 noisy samples stay within ~0.15 rad/s of +1 (clipped at 1): best reward about
  // -3 * 1.85^2 = -10.3. The constant -1 rad/s sample scores 0, so with gamma 20 it takes all the weight:
  // the next best, the constant -0.5 rad/s (-3 * 0.25 = -0.75), weighs exp(20 * -0.75) = 3e-7 beside it.
  auto s = small(64, 3);
  s.sigma = 0.05;
  s.gamma = 20.0;
  s.filter_init = bp::FilterInit::kPrevious;
  for (int k : {0, 5}) {
    s.constant_samples = k;
    bp::Optimizer opt(s);
    bp::ActionSequence m(3, 2);
    m << 0.8, 1.0, 0.8, 1.0, 0.8, 1.0;
    opt.setMean(m);
    bp::RowMatrixXf eps;
    opt.drawNoise(eps);
    bp::ActionBatch a;
    opt.sample(eps, a);
    Eigen::VectorXf r(64);
    for (int n = 0; n < 64; ++n) {
      r(n) = 0.0f;
      for (int h = 0; h < 3; ++h) r(n) -= (a(n, 2 * h + 1) + 1.0f) * (a(n, 2 * h + 1) + 1.0f);
    }
    const int best = opt.update(a, r);
    if (k == 0) {
      EXPECT_GT(opt.mean()(0, 1), 0.7f);
    } else {
      EXPECT_EQ(best, 64 - 5);  // the first constant sample: -1 rad/s
      EXPECT_NEAR(opt.mean()(0, 1), -1.0f, 1e-4f);
    }
  }
}
