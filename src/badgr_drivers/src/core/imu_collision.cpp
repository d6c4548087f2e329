#include "badgr_drivers/core/imu_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "badgr_drivers/core/config_check.hpp"

namespace badgr_drivers {

std::string ImuCollisionConfig::validate() const {
  std::ostringstream drop;
  drop << "moving_gyro_radps (" << moving_gyro_radps << ") must be 0 (no drop required) or >= "
       << "quiet_gyro_radps (" << quiet_gyro_radps << "): a drop goes from moving to quiet";
  return ConfigCheck()
      .in("flip_tilt_rad", flip_tilt_rad, 0.1, M_PI, "in [0.1, pi]")
      .in("tilt_window_s", tilt_window_s, 0.01, 10.0, "in [0.01, 10]")
      .in("min_cmd_speed_mps", min_cmd_speed_mps, 0.01, 10.0, "in [0.01, 10]")
      .in("cmd_timeout_s", cmd_timeout_s, 0.01, 10.0, "in [0.01, 10]")
      .in("impact_window_s", impact_window_s, 0.01, 2.0, "in [0.01, 2]")
      .in("impact_speed_drop_mps", impact_speed_drop_mps, 0.0, 20.0,
          "in [0, 20] (0 disables the impact rule)")
      .in("impact_hold_s", impact_hold_s, 0.0, 10.0, "in [0, 10]")
      .in("quiet_window_s", quiet_window_s, 0.05, 10.0, "in [0.05, 10]")
      .in("quiet_gyro_radps", quiet_gyro_radps, 0.0, 10.0, "in [0, 10] (0 disables the quiet rule)")
      .in("quiet_accel_mps2", quiet_accel_mps2, 0.0, 100.0, "in [0, 100] (0: the accelerometer is not read)")
      .in("moving_gyro_radps", moving_gyro_radps, 0.0, 10.0, "in [0, 10] (0: no drop required)")
      .require(!(quiet_gyro_radps > 0.0 && moving_gyro_radps > 0.0 && moving_gyro_radps < quiet_gyro_radps),
               drop.str())
      .in("stall_speed_ratio", stall_speed_ratio, 0.0, 1.0, "in [0, 1] (0 disables the stall rule)")
      .in("stall_time_s", stall_time_s, 0.0, 10.0, "in [0, 10]")
      .in("odom_timeout_s", odom_timeout_s, 0.01, 10.0, "in [0.01, 10]")
      .in("jump_back_s", jump_back_s, 1e-3, 1e6, "> 0")
      .error();
}

ImuCollision::ImuCollision(const ImuCollisionConfig& config) : guard_(config.jump_back_s) {
  setConfig(config);
}

void ImuCollision::setConfig(const ImuCollisionConfig& config) {
  requireValid(config, "ImuCollisionConfig");
  guard_.setJumpBack(config.jump_back_s);
  config_ = config;
  impact_window_s_ = std::max(config_.impact_window_s, 2.0 * rate_.period_s());
}

void ImuCollision::reset() {
  guard_.reset();
  clearState();
}

void ImuCollision::clearState() {
  rate_.reset();
  samples_.clear();
  result_ = ImuCollisionResult();
  cmd_mps_ = odom_mps_ = TimedValue();
  active_dir_ = 0;
  stall_ = StallTimer();
  impact_ = ImpactLatch();
}

bool ImuCollision::addCommand(double t_s, double linear_mps) {
  return cmd_mps_.set(t_s, linear_mps);
}

bool ImuCollision::addOdometry(double t_s, double linear_mps) {
  return odom_mps_.set(t_s, linear_mps);
}

StampVerdict ImuCollision::addImu(double t_s, const Eigen::Vector3d& accel_mps2,
                                  const Eigen::Vector3d& gyro_radps) {
  const StampVerdict v = guard_.check(t_s, accel_mps2.allFinite() && gyro_radps.allFinite());
  if (!admitted(v)) return v;
  // A clock jump back (sim reset, bag restart): nothing from before the jump is comparable any more.
  if (v == StampVerdict::JUMP_BACK) clearState();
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

  const CommandInForce cmd = commandInForce(cmd_mps_, t_s, config_);
  if (cmd.dir != active_dir_) {  // a new direction (or none): the stall timer restarts
    active_dir_ = cmd.dir;
    active_since_s_ = t_s;
    stall_.running = false;
  }
  r.commanded_speed_mps = cmd.speed_mps;
  const bool odom_fresh = odom_mps_.has && std::fabs(t_s - odom_mps_.t_s) <= config_.odom_timeout_s;
  r.body_speed_mps = odom_fresh ? odom_mps_.value : std::numeric_limits<double>::quiet_NaN();

  const ImuWindowStats w = windowStats(samples_, t_s, impact_window_s_, config_);
  r.angular_speed_radps = w.gyro_quiet_radps;
  r.flipped = flipRule(w.gravity_mps2, config_, &r.tilt_rad);
  r.stalled = stallRule(cmd, odom_fresh, odom_mps_.value, t_s, config_, &stall_);
  r.stuck_quiet = quietRule(cmd, t_s - active_since_s_, w, r.stuck_quiet, config_);
  const double drop = -cmd.dir * w.dv_x_mps;
  r.impact = impactRule(cmd, drop, dyn_norm, t_s, r.stalled || r.stuck_quiet, config_, &impact_);

  r.linear_accel_mps2 = r.impact ? impact_.peak_mps2 : w.accel_quiet_mps2;
  r.speed_drop_mps = r.impact ? impact_.drop_mps : std::max(drop, 0.0);
  r.collision = r.flipped || r.impact || r.stuck_quiet || r.stalled;
  r.kind = eventKind(r.flipped, r.impact, r.stuck_quiet || r.stalled);
}

}  // namespace badgr_drivers
