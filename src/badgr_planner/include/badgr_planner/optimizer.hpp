/**
 * @file optimizer.hpp
 * @brief The zeroth-order stochastic optimizer of BADGR (Kahn et al., after Nagabandi et al. 2019):
 * time-correlated samples around the warm-started running estimate, reward-weighted update.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPTIMIZER_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPTIMIZER_HPP_

#include "badgr_planner/types.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <random>
#include <string>

namespace badgr_planner {

/// Largest accepted gamma: far above any useful value (dynamic_reconfigure allows up to 1000); for the
/// argmax use use_best_sample. Non-finite gammas (and so any that overflow) are rejected too.
constexpr double kMaxGamma = 1e6;

/**
 * @brief The update's normalised weights w_n = exp(gamma (R_n - max R)) / sum, computed in double.
 * @param best set to the index of the highest reward
 * @return false when the weights were unusable (non-finite, or all zero: only possible for a gamma that
 * validation rejects): weights is then one-hot on the best sample, so no NaN plan can come out.
 * Rewards must be finite (the caller checks).
 */
bool rewardWeights(const Eigen::VectorXf& rewards, double gamma, Eigen::VectorXd& weights,
                   Eigen::Index* best);

/// How the filter's a~_{-1} is chosen.
enum class FilterInit {
  kZero,      ///< the paper: a~_{h<0} = 0 in normalised action units, i.e. the centre of the range
  kPrevious,  ///< the authors' released code: the running estimate's first action before the shift
};

/**
 * @brief Optimizer settings; units in the names. Filled from ROS parameters and checked by validate().
 */
struct OptimizerSettings {
  int num_samples = 4096;  ///< N, sampled action sequences [-]
  int horizon = 8;         ///< H, steps per sequence [-]
  double sigma = 1.0;      ///< noise std in units of half the action range [-]
  double beta = 0.6;       ///< time correlation of the samples, in [0, 1] [-]
  double gamma = 50.0;     ///< reward sharpness of the update, in (0, kMaxGamma] [-]
  double dt_s = 0.25;      ///< time between the steps of a sequence (the model's dt) [s]
  std::array<double, kActionDim> action_low{{0.75, -1.0}};  ///< lower limits (m/s, rad/s)
  std::array<double, kActionDim> action_high{{1.25, 1.0}};  ///< upper limits (m/s, rad/s)
  /// Which dimensions are planned; the others are held at fixed_action (the released code planned
  /// only the yaw rate with the linear velocity fixed at 0.8 m/s).
  std::array<bool, kActionDim> planned{{false, true}};
  std::array<double, kActionDim> fixed_action{{0.8, 0.0}};  ///< value of unplanned dims (m/s, rad/s)
  FilterInit filter_init = FilterInit::kZero;
  /// false (the paper): the running estimate is the reward-weighted mean. true (not in the paper): it is
  /// the single best sample; the weighted mean of collision-free samples that pass an obstacle on both
  /// sides can itself collide (see README), the best sample cannot (under the model).
  bool use_best_sample = false;
  /// K (not in the paper; 0 = the paper): the last K of the N samples are replaced by constant sequences,
  /// the yaw rate held for the whole horizon at K values evenly spaced over its limits (low to high; one:
  /// the centre; the linear range instead when only it is planned), a planned linear velocity beside it at
  /// the centre of its range, unplanned dims at their fixed value. The noise around the running estimate
  /// rarely holds a hard turn for the whole horizon, so a plan that is stuck heading into an obstacle can
  /// miss the turn away that the model scores better (README, "Constant samples").
  int constant_samples = 0;

  /// Throws std::invalid_argument with a message naming the bad setting.
  void validate() const;
};

/**
 * @brief MPPI-style optimizer of BADGR's Algorithm 2: one iteration per control step.
 *
 * Running estimate a^_{0:H}. Warm start: the estimate is shifted by s = elapsed / dt steps (the time since
 * the last control step; s = 1 by default, i.e. a control rate of 1 / dt), m_h = a^(h + s) with a^(.)
 * linearly interpolated between steps and held at a^_{H-1} beyond the end. sample(): with m,
 * a~^n_h = beta (m_h + eps^n_h) + (1 - beta) a~^n_{h-1}, eps ~ N(0, (sigma * half range)^2), then every
 * a~ is clipped to the limits. update(): a^ = sum_n exp(gamma (R_n - max R)) a~^n / sum_n exp(...).
 */
class Optimizer {
 public:
  explicit Optimizer(const OptimizerSettings& settings);

  const OptimizerSettings& settings() const { return settings_; }

  /// Sets the running estimate to the fixed action (unplanned dims) / centre of the range (planned).
  void reset();

  /// Draws standard-normal noise, N x 2H (zero columns for unplanned dims).
  void drawNoise(RowMatrixXf& eps);
  /// Seeds the generator of drawNoise().
  void seed(std::uint64_t seed) { rng_.seed(seed); }

  /**
   * @brief Samples N sequences around the shifted running estimate from the given standard-normal
   * noise (N x 2H, the layout of ActionBatch); eps is scaled by sigma * half the range inside.
   */
  void sample(const RowMatrixXf& eps, ActionBatch& actions) const;

  /**
   * @brief Reward-weighted update of the running estimate from the sampled actions and their rewards.
   * @return index of the highest reward.
   * Throws std::invalid_argument on a size mismatch or a non-finite reward. Weights that cannot be
   * normalised fall back to the best sample (weightsFellBack() is then true).
   */
  int update(const ActionBatch& actions, const Eigen::VectorXf& rewards);
  /// True if the last update had to fall back to the best sample (see rewardWeights()).
  bool weightsFellBack() const { return fell_back_; }

  /// The running estimate a^ (H x 2); after update() row 0 is the action to execute.
  const ActionSequence& mean() const { return mean_; }
  /// Replaces the running estimate (tests, warm start from elsewhere); must be H x 2.
  void setMean(const ActionSequence& mean);
  /// The shifted estimate the sampler centres on: m_h = a^(h + s), interpolated, held at a^_{H-1}; for
  /// s = 1 that is m_h = a^_{h+1}, m_{H-1} = a^_{H-1}.
  ActionSequence shiftedMean() const;
  /**
   * @brief Sets the warm-start shift of the next sample() to elapsed_s / dt_s steps, clamped to [0, H]:
   * the time since the last control step (so that at 10 Hz the plan advances 0.1 s a step, not one dt).
   * Throws std::invalid_argument if elapsed_s is negative or not finite.
   */
  void setElapsed(double elapsed_s);
  /// The warm-start shift [steps] (1 until setElapsed() is called).
  double shiftSteps() const { return shift_steps_; }
  /// Changes sigma, beta and gamma at run time (dynamic_reconfigure); validated like the settings.
  void setSampling(double sigma, double beta, double gamma);
  /// Normalised weights of the last update (N).
  const Eigen::VectorXf& weights() const { return weights_; }
  /// Effective sample size of the last update, (sum w)^2 / sum w^2 in [1, N] (0 before the first update).
  double effectiveSampleSize() const { return ess_; }

 private:
  OptimizerSettings settings_;
  ActionSequence mean_;
  Eigen::VectorXf weights_;
  double ess_ = 0.0;
  double shift_steps_ = 1.0;
  bool fell_back_ = false;
  Eigen::VectorXd weights_d_;
  std::mt19937_64 rng_;
};

/// Parses "zero" / "previous"; throws std::invalid_argument otherwise.
FilterInit filterInitFromString(const std::string& name);

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_OPTIMIZER_HPP_
