#include "badgr_drivers/core/imu_rules.hpp"

#include <algorithm>
#include <cmath>

#include "badgr_drivers/core/imu_collision.hpp"

namespace badgr_drivers {

ImuWindowStats windowStats(const std::deque<ImuWindowSample>& samples, double t_s, double impact_window_s,
                           const ImuCollisionConfig& c) {
  // One pass over short lists (100 Hz x 1 s).
  ImuWindowStats w;
  int n_gravity = 0;
  for (const ImuWindowSample& s : samples) {
    const double age = t_s - s.t_s;
    if (age < impact_window_s) w.dv_x_mps += s.dv_x;
    if (age < c.tilt_window_s) {
      w.gravity_mps2 += s.accel;
      ++n_gravity;
    }
    if (age < c.quiet_window_s) {
      w.gyro_quiet_radps += s.gyro_norm;
      w.accel_quiet_mps2 += s.dyn_accel_norm;
      ++w.quiet_samples;
    } else if (age < 2.0 * c.quiet_window_s) {
      w.gyro_before_radps += s.gyro_norm;
      ++w.before_samples;
    }
  }
  if (w.quiet_samples > 0) {
    w.gyro_quiet_radps /= w.quiet_samples;
    w.accel_quiet_mps2 /= w.quiet_samples;
  }
  if (w.before_samples > 0) w.gyro_before_radps /= w.before_samples;
  w.gravity_mps2 /= std::max(n_gravity, 1);
  return w;
}

CommandInForce commandInForce(const TimedValue& cmd_mps, double t_s, const ImuCollisionConfig& c) {
  CommandInForce cmd;
  // cmd_vel has no stamp: a command older than the timeout counts as zero.
  cmd.speed_mps = cmd_mps.has && t_s - cmd_mps.t_s <= c.cmd_timeout_s ? cmd_mps.value : 0.0;
  if (std::fabs(cmd.speed_mps) >= c.min_cmd_speed_mps) cmd.dir = cmd.speed_mps > 0 ? 1 : -1;
  return cmd;
}

bool flipRule(const Eigen::Vector3d& gravity_mps2, const ImuCollisionConfig& c, double* tilt_rad) {
  const double gn = gravity_mps2.norm();
  if (gn > 1.0) *tilt_rad = std::acos(std::max(-1.0, std::min(1.0, gravity_mps2.z() / gn)));
  return *tilt_rad > c.flip_tilt_rad;
}

bool stallRule(const CommandInForce& cmd, bool odom_fresh, double odom_mps, double t_s,
               const ImuCollisionConfig& c, StallTimer* timer) {
  bool stall_now = false;
  if (c.stall_speed_ratio > 0.0 && cmd.dir != 0 && odom_fresh)
    stall_now = cmd.dir * odom_mps < c.stall_speed_ratio * std::fabs(cmd.speed_mps);
  if (stall_now && !timer->running) {
    timer->running = true;
    timer->since_s = t_s;
  }
  if (!stall_now) timer->running = false;
  return timer->running && t_s - timer->since_s >= c.stall_time_s;
}

bool quietRule(const CommandInForce& cmd, double active_for_s, const ImuWindowStats& w, bool was_stuck,
               const ImuCollisionConfig& c) {
  if (c.quiet_gyro_radps <= 0.0 || cmd.dir == 0 || active_for_s < c.quiet_window_s || w.quiet_samples < 3)
    return false;
  // quiet_accel_mps2 0: the accelerometer is not read (wheels spinning against an obstacle shake the body
  // as much as driving does).
  const bool still = w.gyro_quiet_radps < c.quiet_gyro_radps &&
                     (c.quiet_accel_mps2 <= 0.0 || w.accel_quiet_mps2 < c.quiet_accel_mps2);
  // The "sudden drop" (moving_gyro_radps > 0): moving over the window before, itself commanded in the same
  // direction (turning in place before driving off on smooth ground is no drop); once reported it holds
  // while the IMU stays quiet. moving_gyro_radps 0: quiet over a whole commanded window is enough.
  if (c.moving_gyro_radps <= 0.0 || was_stuck) return still;
  return still && active_for_s >= 2.0 * c.quiet_window_s && w.before_samples >= 3 &&
         w.gyro_before_radps > c.moving_gyro_radps;
}

bool impactRule(const CommandInForce& cmd, double drop_mps, double dyn_accel_mps2, double t_s, bool stuck,
                const ImuCollisionConfig& c, ImpactLatch* latch) {
  const int dir = cmd.dir;
  if (c.impact_speed_drop_mps > 0.0 && dir != 0 && drop_mps > c.impact_speed_drop_mps) {
    if (!(latch->active && latch->dir == dir)) {  // a new impact: its own peak and drop
      latch->peak_mps2 = 0.0;
      latch->drop_mps = 0.0;
    }
    latch->until_s = t_s + c.impact_hold_s;
    latch->drop_mps = std::max(latch->drop_mps, drop_mps);
    latch->dir = dir;
  }
  latch->active = dir != 0 && dir == latch->dir && (t_s <= latch->until_s || (latch->active && stuck));
  if (latch->active) {
    latch->peak_mps2 = std::max(latch->peak_mps2, dyn_accel_mps2);
  } else {
    // Once it ends (hold over and not stuck, or the command changed) an impact never comes back by itself.
    latch->until_s = -std::numeric_limits<double>::infinity();
    latch->dir = 0;
  }
  return latch->active;
}

ImuEventKind eventKind(bool flipped, bool impact, bool stuck) {
  if (flipped) return ImuEventKind::FLIP;
  if (impact) return ImuEventKind::IMPACT;
  if (stuck) return ImuEventKind::STUCK;
  return ImuEventKind::NONE;
}

}  // namespace badgr_drivers
