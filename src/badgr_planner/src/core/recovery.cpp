#include "badgr_planner/recovery.hpp"

#include <cmath>
#include <stdexcept>

namespace badgr_planner {

RotateInPlaceRecovery::RotateInPlaceRecovery(double angular_radps, double max_rotation_rad)
    : angular_radps_(angular_radps), max_rotation_rad_(max_rotation_rad) {
  if (!(angular_radps > 0.0) || !std::isfinite(angular_radps))
    throw std::invalid_argument("recovery: angular_radps must be finite and > 0");
  if (!(max_rotation_rad > 0.0) || !std::isfinite(max_rotation_rad))
    throw std::invalid_argument("recovery: max_rotation_rad must be finite and > 0");
}

void RotateInPlaceRecovery::reset() {
  state_ = RecoveryState::kNone;
  rotated_rad_ = 0.0;
  action_.setZero();
}

bool RotateInPlaceRecovery::update(bool path_free, double goal_bearing_rad, double period_s) {
  if (path_free) {
    reset();
    return false;
  }
  if (state_ == RecoveryState::kTrapped) {
    action_.setZero();
    return true;
  }
  if (state_ == RecoveryState::kNone) {
    // Turn towards the goal side; keep that direction until a path is free, so the robot sweeps
    // the whole circle instead of dithering about the blocked heading.
    direction_ = goal_bearing_rad >= 0.0 ? 1.0 : -1.0;
    state_ = RecoveryState::kRotating;
  }
  if (rotated_rad_ >= max_rotation_rad_) {
    state_ = RecoveryState::kTrapped;
    action_.setZero();
    return true;
  }
  rotated_rad_ += angular_radps_ * period_s;
  action_ = Eigen::Vector2f(0.0f, static_cast<float>(direction_ * angular_radps_));
  return true;
}

}  // namespace badgr_planner
