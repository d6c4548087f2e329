#include "badgr_planner/rate_monitor.hpp"

#include <cmath>
#include <stdexcept>

namespace badgr_planner {

RateMonitor::RateMonitor(double window_s) : window_s_(window_s) {
  if (!(window_s > 0.0) || !std::isfinite(window_s))
    throw std::invalid_argument("rate monitor: window_s must be finite and > 0");
}

void RateMonitor::tick(double now_s) {
  if (!stamps_.empty() && now_s < stamps_.back()) stamps_.clear();
  stamps_.push_back(now_s);
  // Keep the ticks inside (now - window, now] and exactly one before them: it starts the first interval.
  while (stamps_.size() >= 2 && stamps_[1] <= now_s - window_s_) stamps_.pop_front();
}

double RateMonitor::rateHz() const {
  if (stamps_.size() < 2) return 0.0;
  const double span = stamps_.back() - stamps_.front();
  return span > 0.0 ? static_cast<double>(stamps_.size() - 1) / span : 0.0;
}

bool RateMonitor::full() const {
  return stamps_.size() >= 2 && stamps_.front() <= stamps_.back() - window_s_ + 1e-9;
}

double RateMonitor::lastIntervalS() const {
  return stamps_.size() < 2 ? 0.0 : stamps_.back() - stamps_[stamps_.size() - 2];
}

}  // namespace badgr_planner
