#include "badgr_planner/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace badgr_planner {

void RecoverySettings::validate() const {
  std::ostringstream err;
  if (!(sweep_s >= 0.0) || !std::isfinite(sweep_s))
    err << "recovery_sweep_s must be >= 0 (got " << sweep_s << "); ";
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    err << "recovery_margin_m must be >= 0 (got " << margin_m << "); ";
  if (!(backup_m >= 0.0) || !std::isfinite(backup_m))
    err << "recovery_backup_m must be >= 0 (got " << backup_m << "); ";
  if (!(backup_mps > 0.0) || !std::isfinite(backup_mps))
    err << "recovery_backup_mps must be > 0 (got " << backup_mps << "); ";
  const std::string msg = err.str();
  if (!msg.empty()) throw std::invalid_argument("invalid recovery settings: " + msg);
}

RotationSweep::RotationSweep(const LidarModelSettings& footprint, double margin_m, double max_step_rad)
    : fp_(footprint), margin_m_(margin_m), max_step_rad_(max_step_rad) {
  fp_.validate();
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    throw std::invalid_argument("rotation sweep: margin_m must be finite and >= 0");
  if (!(max_step_rad > 0.0 && max_step_rad <= 0.17453292519943295 + 1e-12))
    throw std::invalid_argument("rotation sweep: max_step_rad must be in (0, 10 deg]");
}

double RotationSweep::signedDistance(const Eigen::Vector2f& q, double yaw) const {
  return footprintSignedDistance(fp_, q, 0.0, 0.0, yaw);
}

template <typename Pose>
bool RotationSweep::blockedAlong(int steps, Pose pose, double reach,
                                 const std::vector<Eigen::Vector2f>& points, std::string* why) const {
  for (const auto& q : points) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || q.norm() > reach) continue;
    const double now = footprintSignedDistance(fp_, q, 0.0, 0.0, 0.0);
    for (int k = 1; k <= steps; ++k) {
      double x = 0.0, yaw = 0.0;
      pose(k, &x, &yaw);
      const double d = footprintSignedDistance(fp_, q, x, 0.0, yaw);
      if (d < margin_m_ && d < now - 1e-3) {
        if (why) {
          char buf[192];
          if (x != 0.0)
            std::snprintf(buf, sizeof(buf),
                          "scan point (%.2f, %.2f) m would come %.2f m from the footprint (margin %.2f m) "
                          "after backing up %.2f m",
                          q.x(), q.y(), d, margin_m_, -x);
          else
            std::snprintf(buf, sizeof(buf),
                          "scan point (%.2f, %.2f) m would come %.2f m from the footprint (margin %.2f m) "
                          "after turning %.0f deg",
                          q.x(), q.y(), d, margin_m_, yaw * 57.29577951308232);
          *why = buf;
        }
        return true;
      }
    }
  }
  return false;
}

bool RotationSweep::blocked(double rotation_rad, const std::vector<Eigen::Vector2f>& points,
                            std::string* why) const {
  // Only points within the circle the footprint sweeps (half-diagonal + offset + margin) can matter.
  const double reach = std::hypot(0.5 * fp_.footprint_length_m, 0.5 * fp_.footprint_width_m) +
                       std::fabs(fp_.base_offset_x_m) + margin_m_;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(rotation_rad) / max_step_rad_ - 1e-9)));
  return blockedAlong(
      steps, [&](int k, double* x, double* yaw) { *x = 0.0; *yaw = rotation_rad * k / steps; }, reach, points,
      why);
}

bool RotationSweep::blockedReversing(double distance_m, const std::vector<Eigen::Vector2f>& points,
                                     std::string* why) const {
  if (!(distance_m >= 0.0) || !std::isfinite(distance_m))
    throw std::invalid_argument("rotation sweep: the reversing distance must be finite and >= 0");
  const double reach = std::hypot(0.5 * fp_.footprint_length_m, 0.5 * fp_.footprint_width_m) +
                       std::fabs(fp_.base_offset_x_m) + margin_m_ + distance_m;
  const int steps = std::max(1, static_cast<int>(std::ceil(distance_m / 0.02 - 1e-9)));
  return blockedAlong(
      steps, [&](int k, double* x, double* yaw) { *x = -distance_m * k / steps; *yaw = 0.0; }, reach, points,
      why);
}

RotateInPlaceRecovery::RotateInPlaceRecovery(double angular_radps, double max_rotation_rad,
                                             const LidarModelSettings& footprint, double sweep_time_s,
                                             double sweep_margin_m, double backup_speed_mps,
                                             double max_backup_m)
    : angular_radps_(angular_radps),
      max_rotation_rad_(max_rotation_rad),
      sweep_time_s_(sweep_time_s),
      backup_speed_mps_(backup_speed_mps),
      max_backup_m_(max_backup_m),
      sweep_(footprint, sweep_margin_m) {
  if (!(angular_radps > 0.0) || !std::isfinite(angular_radps))
    throw std::invalid_argument("recovery: angular_radps must be finite and > 0");
  if (!(max_rotation_rad > 0.0) || !std::isfinite(max_rotation_rad))
    throw std::invalid_argument("recovery: max_rotation_rad must be finite and > 0");
  if (!(sweep_time_s >= 0.0) || !std::isfinite(sweep_time_s))
    throw std::invalid_argument("recovery: sweep_time_s must be finite and >= 0");
  if (!(backup_speed_mps > 0.0) || !std::isfinite(backup_speed_mps))
    throw std::invalid_argument("recovery: backup_speed_mps must be finite and > 0");
  if (!(max_backup_m >= 0.0) || !std::isfinite(max_backup_m))
    throw std::invalid_argument("recovery: max_backup_m must be finite and >= 0");
}

void RotateInPlaceRecovery::reset() {
  state_ = RecoveryState::kNone;
  rotated_rad_ = 0.0;
  reversals_ = 0;
  backed_up_m_ = 0.0;
  backing_up_ = false;
  reason_.clear();
  action_.setZero();
}

void RotateInPlaceRecovery::trap(const std::string& why) {
  state_ = RecoveryState::kTrapped;
  reason_ = why;
  backing_up_ = false;
  action_.setZero();
}

void RotateInPlaceRecovery::backUpOrTrap(const std::string& why, double period_s,
                                         const std::vector<Eigen::Vector2f>& points) {
  if (backed_up_m_ + 1e-9 >= max_backup_m_) {
    char after[48] = "";
    if (max_backup_m_ > 0.0) std::snprintf(after, sizeof(after), ", after backing up %.2f m", backed_up_m_);
    trap("rotating in place is blocked both ways (" + why + ")" + after);
    return;
  }
  // The reversing of the next period (and of the time the chassis takes to stop) must keep the rear clear.
  const double step = std::min(backup_speed_mps_ * period_s, max_backup_m_ - backed_up_m_);
  std::string rear;
  if (sweep_.blockedReversing(backup_speed_mps_ * std::max(period_s, sweep_time_s_), points, &rear)) {
    trap("rotating in place is blocked both ways (" + why + ") and so is backing up (" + rear + ")");
    return;
  }
  backed_up_m_ += step;
  backing_up_ = true;
  reversals_ = 0;  // once backed up, both turns are tried again
  reason_ = "backing up: rotating in place is blocked both ways (" + why + ")";
  action_ = Eigen::Vector2f(static_cast<float>(-backup_speed_mps_), 0.0f);
}

bool RotateInPlaceRecovery::update(bool path_free, double goal_bearing_rad, double period_s) {
  static const std::vector<Eigen::Vector2f> kNoPoints;
  return update(path_free, goal_bearing_rad, period_s, kNoPoints);
}

bool RotateInPlaceRecovery::update(bool path_free, double goal_bearing_rad, double period_s,
                                   const std::vector<Eigen::Vector2f>& scan_points) {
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
    trap("no collision-free path after a full rotation");
    return true;
  }
  // The rotation of the next period (and of the time the chassis takes to stop) must keep the footprint
  // clear; blocked this way, turn the other way (once); blocked both ways, back up or trapped.
  const double sweep = angular_radps_ * std::max(period_s, sweep_time_s_);
  backing_up_ = false;
  std::string why;
  if (sweep_.blocked(direction_ * sweep, scan_points, &why)) {
    const char* side = direction_ > 0 ? "left" : "right";
    const char* other_side = direction_ > 0 ? "right" : "left";
    if (reversals_ > 0) {
      backUpOrTrap(std::string("the ") + other_side + " turn was blocked before; now " + side + ": " + why,
                   period_s, scan_points);
      return true;
    }
    std::string other;
    if (sweep_.blocked(-direction_ * sweep, scan_points, &other)) {
      backUpOrTrap(std::string(side) + ": " + why + "; " + other_side + ": " + other, period_s, scan_points);
      return true;
    }
    direction_ = -direction_;
    ++reversals_;
    reason_ = std::string("turning ") + (direction_ > 0 ? "left" : "right") + " instead: " + why;
  }
  rotated_rad_ += angular_radps_ * period_s;
  action_ = Eigen::Vector2f(0.0f, static_cast<float>(direction_ * angular_radps_));
  return true;
}

}  // namespace badgr_planner
