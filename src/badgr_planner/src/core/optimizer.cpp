#include "badgr_planner/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace badgr_planner {

void OptimizerSettings::validate() const {
  std::ostringstream err;
  if (num_samples < 1) err << "num_samples must be >= 1 (got " << num_samples << "); ";
  if (horizon < 1) err << "horizon must be >= 1 (got " << horizon << "); ";
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    err << "sigma must be finite and >= 0 (got " << sigma << "); ";
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) err << "dt_s must be finite and > 0 (got " << dt_s << "); ";
  if (!(beta >= 0.0 && beta <= 1.0)) err << "beta must be in [0, 1] (got " << beta << "); ";
  if (!(gamma > 0.0 && gamma <= kMaxGamma))
    err << "gamma must be finite and in (0, " << kMaxGamma << "] (got " << gamma << "); ";
  for (int d = 0; d < kActionDim; ++d) {
    if (!std::isfinite(action_low[d]) || !std::isfinite(action_high[d]) || !(action_low[d] <= action_high[d]))
      err << "action limits of dim " << d << " must be finite with low <= high (got " << action_low[d] << ", "
          << action_high[d] << "); ";
    if (!planned[d] && !(fixed_action[d] >= action_low[d] && fixed_action[d] <= action_high[d]))
      err << "fixed action of dim " << d << " (" << fixed_action[d] << ") must lie within the limits ["
          << action_low[d] << ", " << action_high[d] << "]; ";
  }
  if (!planned[0] && !planned[1]) err << "at least one action dimension must be planned; ";
  if (constant_samples < 0 || constant_samples > num_samples)
    err << "constant_samples must be in [0, num_samples] (got " << constant_samples << "); ";
  const std::string msg = err.str();
  if (!msg.empty()) throw std::invalid_argument("invalid optimizer settings: " + msg);
}

bool rewardWeights(const Eigen::VectorXf& rewards, double gamma, Eigen::VectorXd& weights,
                   Eigen::Index* best) {
  Eigen::Index b = 0;
  const double rmax = rewards.size() > 0 ? static_cast<double>(rewards.maxCoeff(&b)) : 0.0;
  if (best) *best = b;
  // exp(gamma (R - max R)) is in [0, 1] with 1 at the best for any finite gamma: the sum is >= 1. In double
  // so that neither gamma nor gamma * (R - max R) can overflow float.
  weights = ((rewards.cast<double>().array() - rmax) * gamma).exp().matrix();
  const double sum = weights.sum();
  if (std::isfinite(sum) && sum > 0.0 && weights.allFinite()) {
    weights /= sum;
    return true;
  }
  weights.setZero(rewards.size());
  if (rewards.size() > 0) weights(b) = 1.0;
  return false;
}

FilterInit filterInitFromString(const std::string& name) {
  if (name == "zero") return FilterInit::kZero;
  if (name == "previous") return FilterInit::kPrevious;
  throw std::invalid_argument("filter_init must be 'zero' or 'previous' (got '" + name + "')");
}

Optimizer::Optimizer(const OptimizerSettings& settings) : settings_(settings), rng_(0) {
  settings_.validate();
  reset();
}

void Optimizer::reset() {
  mean_.resize(settings_.horizon, kActionDim);
  for (int d = 0; d < kActionDim; ++d) {
    const double centre = 0.5 * (settings_.action_low[d] + settings_.action_high[d]);
    mean_.col(d).setConstant(static_cast<float>(settings_.planned[d] ? centre : settings_.fixed_action[d]));
  }
  weights_.resize(0);
  ess_ = 0.0;
  fell_back_ = false;
}

void Optimizer::setSampling(double sigma, double beta, double gamma) {
  OptimizerSettings s = settings_;
  s.sigma = sigma;
  s.beta = beta;
  s.gamma = gamma;
  s.validate();
  settings_ = s;
}

void Optimizer::setMean(const ActionSequence& mean) {
  if (mean.rows() != settings_.horizon)
    throw std::invalid_argument("setMean: expected " + std::to_string(settings_.horizon) + " rows");
  mean_ = mean;
}

void Optimizer::setElapsed(double elapsed_s) {
  if (!(elapsed_s >= 0.0) || !std::isfinite(elapsed_s))
    throw std::invalid_argument("setElapsed: elapsed time must be finite and >= 0 (got " +
                                std::to_string(elapsed_s) + ")");
  shift_steps_ = std::min(elapsed_s / settings_.dt_s, static_cast<double>(settings_.horizon));
}

ActionSequence Optimizer::shiftedMean() const {
  const int H = settings_.horizon;
  ActionSequence shifted(H, kActionDim);
  for (int h = 0; h < H; ++h) {
    // a^(t) at t = h + s: linear between steps, the last step held beyond the end.
    const double t = h + shift_steps_;
    const int i = static_cast<int>(std::floor(t));
    if (i >= H - 1) {
      shifted.row(h) = mean_.row(H - 1);
      continue;
    }
    const float f = static_cast<float>(t - i);
    if (f == 0.0f)
      shifted.row(h) = mean_.row(i);  // whole steps copy exactly (4 Hz: m_h = a^_{h+1})
    else
      shifted.row(h) = (1.0f - f) * mean_.row(i) + f * mean_.row(i + 1);
  }
  return shifted;
}

void Optimizer::drawNoise(RowMatrixXf& eps) {
  const int N = settings_.num_samples, H = settings_.horizon;
  eps.resize(N, kActionDim * H);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (int n = 0; n < N; ++n) {
    float* row = eps.row(n).data();
    for (int h = 0; h < H; ++h)
      for (int d = 0; d < kActionDim; ++d)
        row[kActionDim * h + d] = settings_.planned[d] ? normal(rng_) : 0.0f;
  }
}

void Optimizer::sample(const RowMatrixXf& eps, ActionBatch& actions) const {
  const int N = settings_.num_samples, H = settings_.horizon;
  if (eps.rows() != N || eps.cols() != kActionDim * H)
    throw std::invalid_argument("sample: eps must be " + std::to_string(N) + " x " +
                                std::to_string(kActionDim * H));
  const ActionSequence shifted = shiftedMean();
  actions.resize(N, kActionDim * H);
  const float beta = static_cast<float>(settings_.beta);
  for (int d = 0; d < kActionDim; ++d) {
    const float lo = static_cast<float>(settings_.action_low[d]);
    const float hi = static_cast<float>(settings_.action_high[d]);
    if (!settings_.planned[d]) {
      const float fixed = static_cast<float>(settings_.fixed_action[d]);
      for (int h = 0; h < H; ++h) actions.col(kActionDim * h + d).setConstant(fixed);
      continue;
    }
    const float scale =
        static_cast<float>(settings_.sigma * 0.5 * (settings_.action_high[d] - settings_.action_low[d]));
    // a~_{-1}: the paper's 0 in normalised units (centre of the range), or the released code's a^_0.
    const float init = settings_.filter_init == FilterInit::kZero ? 0.5f * (lo + hi) : mean_(0, d);
    // Column-wise over the N samples: Eigen vectorises each step. The recursion uses the unclipped
    // previous sample, as the paper writes the filter before the clip (and the released code does).
    Eigen::ArrayXf prev = Eigen::ArrayXf::Constant(N, init);
    for (int h = 0; h < H; ++h) {
      const int c = kActionDim * h + d;
      Eigen::ArrayXf cur = beta * (shifted(h, d) + scale * eps.col(c).array()) + (1.0f - beta) * prev;
      actions.col(c) = cur.max(lo).min(hi).matrix();
      prev.swap(cur);
    }
  }
  // The last K samples: constant sequences spanning the yaw-rate range (the linear range when only it is
  // planned); a planned linear dim beside a planned yaw rate is held at its centre, unplanned dims keep
  // their fixed value from above.
  const int K = settings_.constant_samples;
  const int swept = settings_.planned[kAngular] ? kAngular : kLinear;
  for (int k = 0; k < K; ++k) {
    const int n = N - K + k;
    const double f = K == 1 ? 0.5 : static_cast<double>(k) / (K - 1);
    for (int d = 0; d < kActionDim; ++d) {
      if (!settings_.planned[d]) continue;
      const double g = d == swept ? f : 0.5;
      const float v = static_cast<float>(settings_.action_low[d] +
                                         g * (settings_.action_high[d] - settings_.action_low[d]));
      for (int h = 0; h < H; ++h) actions(n, kActionDim * h + d) = v;
    }
  }
}

int Optimizer::update(const ActionBatch& actions, const Eigen::VectorXf& rewards) {
  const int N = settings_.num_samples, H = settings_.horizon;
  if (actions.rows() != N || actions.cols() != kActionDim * H || rewards.size() != N)
    throw std::invalid_argument("update: actions must be N x 2H and rewards N");
  if (!rewards.allFinite())
    throw std::invalid_argument("update: a reward is not finite (NaN/inf model output?)");
  Eigen::Index best = 0;
  fell_back_ = !rewardWeights(rewards, settings_.gamma, weights_d_, &best);
  weights_ = weights_d_.cast<float>();
  ess_ = 1.0 / weights_d_.squaredNorm();  // normalised: (sum w)^2 = 1
  const Eigen::RowVectorXf avg =
      settings_.use_best_sample || fell_back_
          ? Eigen::RowVectorXf(actions.row(best))
          : Eigen::RowVectorXf((weights_d_.transpose() * actions.cast<double>()).cast<float>());
  for (int h = 0; h < H; ++h)
    for (int d = 0; d < kActionDim; ++d) mean_(h, d) = avg(kActionDim * h + d);
  return static_cast<int>(best);
}

}  // namespace badgr_planner
