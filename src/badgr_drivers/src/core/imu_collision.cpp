#include "badgr_drivers/core/imu_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace badgr_drivers {

namespace {
bool inRange(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}
}  // namespace

std::string ImuCollisionConfig::validate() const {
  std::ostringstream err;
  if (!inRange(flip_tilt_rad, 0.1, M_PI))
    err << "flip_tilt_rad must be in [0.1, pi], got " << flip_tilt_rad;
  else if (!inRange(tilt_window_s, 0.01, 10.0))
    err << "tilt_window_s must be in [0.01, 10], got " << tilt_window_s;
  else if (!inRange(min_cmd_speed_mps, 0.01, 10.0))
    err << "min_cmd_speed_mps must be in [0.01, 10], got " << min_cmd_speed_mps;
  else if (!inRange(cmd_timeout_s, 0.01, 10.0))
    err << "cmd_timeout_s must be in [0.01, 10], got " << cmd_timeout_s;
  else if (!inRange(impact_window_s, 0.01, 2.0))
    err << "impact_window_s must be in [0.01, 2], got " << impact_window_s;
  else if (!inRange(impact_speed_drop_mps, 0.0, 20.0))
    err << "impact_speed_drop_mps must be in [0, 20] (0 disables the impact rule), got "
        << impact_speed_drop_mps;
  else if (!inRange(impact_hold_s, 0.0, 10.0))
    err << "impact_hold_s must be in [0, 10], got " << impact_hold_s;
  else if (!inRange(quiet_window_s, 0.05, 10.0))
    err << "quiet_window_s must be in [0.05, 10], got " << quiet_window_s;
  else if (!inRange(quiet_gyro_radps, 0.0, 10.0))
    err << "quiet_gyro_radps must be in [0, 10] (0 disables the quiet rule), got " << quiet_gyro_radps;
  else if (!inRange(quiet_accel_mps2, 0.0, 100.0))
    err << "quiet_accel_mps2 must be in [0, 100], got " << quiet_accel_mps2;
  else if (!inRange(moving_gyro_radps, 0.0, 10.0))
    err << "moving_gyro_radps must be in [0, 10], got " << moving_gyro_radps;
  else if (quiet_gyro_radps > 0.0 && moving_gyro_radps < quiet_gyro_radps)
    err << "moving_gyro_radps (" << moving_gyro_radps << ") must be >= quiet_gyro_radps (" << quiet_gyro_radps
        << "): a drop goes from moving to quiet";
  else if (!inRange(stall_speed_ratio, 0.0, 1.0))
    err << "stall_speed_ratio must be in [0, 1] (0 disables the stall rule), got " << stall_speed_ratio;
  else if (!inRange(stall_time_s, 0.0, 10.0))
    err << "stall_time_s must be in [0, 10], got " << stall_time_s;
  else if (!inRange(odom_timeout_s, 0.01, 10.0))
    err << "odom_timeout_s must be in [0.01, 10], got " << odom_timeout_s;
  else if (!inRange(jump_back_s, 1e-3, 1e6))
    err << "jump_back_s must be > 0, got " << jump_back_s;
  return err.str();
}

ImuCollision::ImuCollision(const ImuCollisionConfig& config) : guard_(config.jump_back_s) {
  setConfig(config);
}

void ImuCollision::setConfig(const ImuCollisionConfig& config) {
  const std::string err = config.validate();
  if (!err.empty()) throw std::invalid_argument("ImuCollisionConfig: " + err);
  if (config.jump_back_s != config_.jump_back_s) {
    const bool had = guard_.hasStamp();
    const double newest = guard_.newest();
    guard_ = StampGuard(config.jump_back_s);
    if (had) guard_.check(newest);
  }
  config_ = config;
  impact_window_s_ = std::max(config_.impact_window_s, 2.0 * rate_.period_s());
}

void ImuCollision::reset() {
  guard_.reset();
  rate_.reset();
  samples_.clear();
  result_ = ImuCollisionResult();
  has_cmd_ = has_odom_ = false;
  active_dir_ = 0;
  stall_running_ = false;
  impact_until_s_ = -std::numeric_limits<double>::infinity();
  impact_peak_mps2_ = 0.0;
  impact_drop_mps_ = 0.0;
  impact_dir_ = 0;
}

bool ImuCollision::addCommand(double t_s, double linear_mps) {
  if (!std::isfinite(t_s) || !std::isfinite(linear_mps)) return false;
  has_cmd_ = true;
  cmd_t_s_ = t_s;
  cmd_mps_ = linear_mps;
  return true;
}

bool ImuCollision::addOdometry(double t_s, double linear_mps) {
  if (!std::isfinite(t_s) || !std::isfinite(linear_mps)) return false;
  has_odom_ = true;
  odom_t_s_ = t_s;
  odom_mps_ = linear_mps;
  return true;
}

StampVerdict ImuCollision::addImu(double t_s, const Eigen::Vector3d& accel_mps2,
                                  const Eigen::Vector3d& gyro_radps) {
  if (!accel_mps2.allFinite() || !gyro_radps.allFinite()) return StampVerdict::NOT_FINITE;
  const StampVerdict v = guard_.check(t_s);
  if (v == StampVerdict::OUT_OF_ORDER || v == StampVerdict::NOT_FINITE) return v;
  if (v == StampVerdict::JUMP_BACK) {
    // A clock jump back (sim reset, bag restart): nothing from before the jump is comparable any more.
    reset();
    guard_.check(t_s);
  }
  rate_.add(t_s);
  // Windows sized by time: at a slow IMU the integration step and the impact window grow to two sample
  // periods (100 Hz: 0.02 s, so 0.05 s and impact_window_s stay; 8.3 Hz: 0.24 s).
  const double two_periods = 2.0 * rate_.period_s();
  // Gravity estimate: mean specific force over the tilt window before this sample.
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int n = 0;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->t_s > t_s - config_.tilt_window_s; ++it) {
    g += it->accel;
    ++n;
  }
  g = n > 0 ? Eigen::Vector3d(g / n) : accel_mps2;
  const Eigen::Vector3d dyn = accel_mps2 - g;
  // Integration step: time since the previous sample, capped so that a gap does not become a jolt.
  const double dt = samples_.empty() ? 0.0 : std::min(t_s - samples_.back().t_s, std::max(0.05, two_periods));
  impact_window_s_ = std::max(config_.impact_window_s, two_periods);
  samples_.push_back({t_s, accel_mps2, gyro_radps.norm(), dyn.norm(), dyn.x() * dt});
  const double keep_s =
      std::max({config_.tilt_window_s, 2.0 * config_.quiet_window_s, impact_window_s_});
  while (!samples_.empty() && samples_.front().t_s <= t_s - keep_s) samples_.pop_front();
  evaluate(t_s, dyn.norm());
  return v;
}

void ImuCollision::evaluate(double t_s, double dyn_norm) {
  ImuCollisionResult& r = result_;
  r.valid = true;
  r.stamp_s = t_s;
  r.rate_hz = rate_.rate_hz();
  r.impact_window_s = impact_window_s_;

  // Command in force and its direction.
  const bool cmd_fresh = has_cmd_ && t_s - cmd_t_s_ <= config_.cmd_timeout_s;
  const double cmd = cmd_fresh ? cmd_mps_ : 0.0;
  const int dir = std::fabs(cmd) >= config_.min_cmd_speed_mps ? (cmd > 0 ? 1 : -1) : 0;
  if (dir != active_dir_) {
    active_dir_ = dir;
    active_since_s_ = t_s;
    stall_running_ = false;
  }
  r.commanded_speed_mps = cmd;
  const bool odom_fresh = has_odom_ && std::fabs(t_s - odom_t_s_) <= config_.odom_timeout_s;
  r.body_speed_mps = odom_fresh ? odom_mps_ : std::numeric_limits<double>::quiet_NaN();

  // Window statistics (sample lists are short: 100 Hz x 1 s).
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int ng = 0, nq = 0, np = 0;
  double gyro_q = 0, acc_q = 0, gyro_p = 0, dv_x = 0;
  for (const Sample& s : samples_) {
    const double age = t_s - s.t_s;
    if (age < impact_window_s_) dv_x += s.dv_x;
    if (age < config_.tilt_window_s) {
      g += s.accel;
      ++ng;
    }
    if (age < config_.quiet_window_s) {
      gyro_q += s.gyro_norm;
      acc_q += s.dyn_accel_norm;
      ++nq;
    } else if (age < 2.0 * config_.quiet_window_s) {
      gyro_p += s.gyro_norm;
      ++np;
    }
  }
  if (nq > 0) {
    gyro_q /= nq;
    acc_q /= nq;
  }
  if (np > 0) gyro_p /= np;
  r.angular_speed_radps = gyro_q;

  // Flip: tilt of the gravity estimate; kept from before while the estimate is near zero (free fall).
  g /= std::max(ng, 1);
  const double gn = g.norm();
  if (gn > 1.0) r.tilt_rad = std::acos(std::max(-1.0, std::min(1.0, g.z() / gn)));
  r.flipped = r.tilt_rad > config_.flip_tilt_rad;

  // Stall (odometry): commanded to move, measured speed far below the command, for stall_time_s.
  bool stall_now = false;
  if (config_.stall_speed_ratio > 0.0 && dir != 0 && odom_fresh)
    stall_now = dir * odom_mps_ < config_.stall_speed_ratio * std::fabs(cmd);
  if (stall_now && !stall_running_) {
    stall_running_ = true;
    stall_since_s_ = t_s;
  }
  if (!stall_now) stall_running_ = false;
  r.stalled = stall_running_ && t_s - stall_since_s_ >= config_.stall_time_s;

  // Stuck (IMU quiet): commanded for a whole window, IMU quiet over it after moving over the one before
  // (the "sudden drop"); once reported it holds while the IMU stays quiet and the command stays.
  bool quiet = false;
  if (config_.quiet_gyro_radps > 0.0 && dir != 0 && t_s - active_since_s_ >= config_.quiet_window_s &&
      nq >= 3) {
    const bool still = gyro_q < config_.quiet_gyro_radps && acc_q < config_.quiet_accel_mps2;
    quiet = still && (r.stuck_quiet || (np >= 3 && gyro_p > config_.moving_gyro_radps));
  }
  r.stuck_quiet = quiet;

  // Impact: speed lost along the commanded direction within the impact window (integrated gravity-free
  // acceleration); held for impact_hold_s or while stuck.
  const double drop = -dir * dv_x;
  if (config_.impact_speed_drop_mps > 0.0 && dir != 0 && drop > config_.impact_speed_drop_mps) {
    if (!(r.impact && impact_dir_ == dir)) {
      impact_peak_mps2_ = 0.0;
      impact_drop_mps_ = 0.0;
    }
    impact_until_s_ = t_s + config_.impact_hold_s;
    impact_drop_mps_ = std::max(impact_drop_mps_, drop);
    impact_dir_ = dir;
  }
  r.impact = dir != 0 && dir == impact_dir_ && (t_s <= impact_until_s_ || (r.impact && (r.stalled || quiet)));
  if (r.impact) impact_peak_mps2_ = std::max(impact_peak_mps2_, dyn_norm);
  if (!r.impact) {
    // Once it ends (hold over and not stuck, or the command changed) an impact never comes back by itself.
    impact_until_s_ = -std::numeric_limits<double>::infinity();
    impact_dir_ = 0;
  }

  r.linear_accel_mps2 = r.impact ? impact_peak_mps2_ : acc_q;
  r.speed_drop_mps = r.impact ? impact_drop_mps_ : std::max(drop, 0.0);
  r.collision = r.flipped || r.impact || r.stuck_quiet || r.stalled;
  if (r.flipped)
    r.kind = ImuEventKind::FLIP;
  else if (r.impact)
    r.kind = ImuEventKind::IMPACT;
  else if (r.stuck_quiet || r.stalled)
    r.kind = ImuEventKind::STUCK;
  else
    r.kind = ImuEventKind::NONE;
}

}  // namespace badgr_drivers
