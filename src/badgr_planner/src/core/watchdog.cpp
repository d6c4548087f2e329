#include "badgr_planner/watchdog.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace badgr_planner {

void Watchdog::addInput(const std::string& name, double max_age_s) {
  if (!(max_age_s > 0.0) || !std::isfinite(max_age_s))
    throw std::invalid_argument("max age of input '" + name + "' must be finite and > 0");
  inputs_[name] = Input{max_age_s, 0.0, false};
}

void Watchdog::stamp(const std::string& name, double stamp_s) {
  auto it = inputs_.find(name);
  if (it == inputs_.end()) throw std::invalid_argument("watchdog: unknown input '" + name + "'");
  it->second.last_s = stamp_s;
  it->second.seen = true;
}

std::vector<std::string> Watchdog::stale(double now_s) const {
  std::vector<std::string> out;
  for (const auto& kv : inputs_) {
    const Input& in = kv.second;
    if (!in.seen || std::fabs(now_s - in.last_s) > in.max_age_s) out.push_back(kv.first);
  }
  return out;
}

std::string Watchdog::describe(double now_s) const {
  std::string s;
  for (const auto& name : stale(now_s)) {
    const Input& in = inputs_.at(name);
    char buf[128];
    if (!in.seen)
      std::snprintf(buf, sizeof(buf), "%s (never received)", name.c_str());
    else
      std::snprintf(buf, sizeof(buf), "%s (age %.2f s, limit %.2f s)", name.c_str(), now_s - in.last_s,
                    in.max_age_s);
    if (!s.empty()) s += ", ";
    s += buf;
  }
  return s;
}

void Watchdog::clear() {
  for (auto& kv : inputs_) kv.second.seen = false;
}

}  // namespace badgr_planner
