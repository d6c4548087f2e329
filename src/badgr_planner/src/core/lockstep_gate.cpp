#include "badgr_planner/lockstep_gate.hpp"

#include <utility>

namespace badgr_planner {

LockstepGate::LockstepGate(std::vector<std::string> inputs) {
  for (auto& name : inputs) received_s_[std::move(name)] = 0.0;
}

void LockstepGate::received(const std::string& name, double stamp_s) {
  auto it = received_s_.find(name);
  if (it != received_s_.end() && stamp_s > it->second) it->second = stamp_s;
}

LockstepGate::Tick LockstepGate::tick(double tick_s, const std::map<std::string, double>& published_s) {
  if (answered_s_ && tick_s <= *answered_s_ + kStampEpsS)
    return tick_s >= *answered_s_ - kStampEpsS ? Tick::kRepeat : Tick::kOld;
  pending_s_ = tick_s;
  wanted_s_.clear();
  for (const auto& [name, stamp] : published_s)
    if (received_s_.count(name) && stamp > 0.0) wanted_s_[name] = stamp;
  return Tick::kNew;
}

std::optional<double> LockstepGate::take() {
  if (!pending_s_ || !missing().empty()) return std::nullopt;
  answered_s_ = pending_s_;
  pending_s_.reset();
  return answered_s_;
}

std::vector<std::string> LockstepGate::missing() const {
  std::vector<std::string> out;
  if (!pending_s_) return out;
  for (const auto& [name, stamp] : wanted_s_)
    if (received_s_.at(name) < stamp - kStampEpsS) out.push_back(name);
  return out;
}

}  // namespace badgr_planner
