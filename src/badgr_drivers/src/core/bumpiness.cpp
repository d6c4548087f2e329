#include "badgr_drivers/core/bumpiness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "badgr_drivers/core/config_check.hpp"

namespace badgr_drivers {

std::string BumpinessConfig::validate() const {
  return ConfigCheck()
      .above("window_s", window_s, 0.0, 60.0, "in (0, 60]")
      .in("threshold_radps", threshold_radps, 0.0, 50.0, "in [0, 50]")
      .count("min_samples", min_samples, 1, 100000, "in [1, 100000]")
      .above("jump_back_s", jump_back_s, 0.0, std::numeric_limits<double>::infinity(), "> 0")
      .error();
}

Bumpiness::Bumpiness(const BumpinessConfig& config) : guard_(config.jump_back_s) {
  setConfig(config);
}

void Bumpiness::setConfig(const BumpinessConfig& config) {
  requireValid(config, "BumpinessConfig");
  config_ = config;
  guard_.setJumpBack(config_.jump_back_s);
  evict();
}

StampVerdict Bumpiness::addSample(double t_s, double wx_radps, double wy_radps) {
  const StampVerdict v = guard_.check(t_s, std::isfinite(wx_radps) && std::isfinite(wy_radps));
  if (!admitted(v)) return v;
  if (v == StampVerdict::JUMP_BACK) {
    window_.clear();
    rate_.reset();
  }
  rate_.add(t_s);
  const double rate = std::hypot(wx_radps, wy_radps);
  window_.push_back({t_s, rate});
  evict();
  return v;
}

void Bumpiness::evict() {
  if (window_.empty()) return;
  // Keep samples with t > newest - window: a 0.25 s window at 100 Hz holds 25 samples.
  const double cutoff = window_.back().t_s - config_.window_s;
  while (!window_.empty() && window_.front().t_s <= cutoff) window_.pop_front();
}

BumpinessResult Bumpiness::result() const {
  BumpinessResult r;
  r.samples = window_.size();
  r.required_samples = static_cast<std::size_t>(config_.min_samples);
  r.rate_hz = rate_.rate_hz();
  const double period = rate_.period_s();
  if (period > 0.0) {
    // A window (t_newest - window_s, t_newest] holds floor(window_s / period) samples at this rate (the
    // 1e-6 absorbs stamp rounding: 0.5 s at 100 Hz is 50). 100 Hz, 0.5 s: 50 >= 5, nothing changes;
    // 8.3 Hz: 4 < 5, so 4 are required and the label is given.
    const auto capacity =
        static_cast<std::size_t>(std::max(1.0, std::floor(config_.window_s / period + 1e-6)));
    if (capacity < r.required_samples) {
      r.required_samples = capacity;
      r.rate_limited = true;
    }
  }
  if (r.samples == 0) return r;
  // Summed afresh on every call (25 samples at 100 Hz / 0.25 s): no running sum to drift.
  double sum = 0.0;
  for (const Sample& s : window_) sum += s.rate_radps;
  r.angular_speed_radps = sum / static_cast<double>(r.samples);
  r.newest_stamp_s = window_.back().t_s;
  r.bumpy =
      r.samples >= r.required_samples && r.angular_speed_radps > config_.threshold_radps;
  return r;
}

}  // namespace badgr_drivers
