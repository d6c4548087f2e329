/**
 * @file imu_rules.hpp
 * @brief ROS-free rules of the IMU collision detector, one function each (command in force, flip, odometry
 *        stall, IMU-quiet stuck, impact) plus the window statistics they read and the event kind they make.
 *        ImuCollision::evaluate composes them; each has its own gtest (test_imu_rules.cpp).
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_RULES_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_RULES_HPP_

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>

namespace badgr_drivers {

struct ImuCollisionConfig;                 // imu_collision.hpp
enum class ImuEventKind : std::uint8_t;    // imu_collision.hpp

/** @brief One accepted IMU sample as the windows keep it. */
struct ImuWindowSample {
  double t_s;
  Eigen::Vector3d accel;  ///< specific force in base_link [m/s^2]
  double gyro_norm;       ///< |w| [rad/s]
  double dyn_accel_norm;  ///< |accel - gravity estimate| at arrival [m/s^2]
  double dv_x;            ///< (accel - gravity estimate).x * (time since the previous sample) [m/s]
};

/** @brief Statistics of the windows ending at one stamp (ages t - t_sample). */
struct ImuWindowStats {
  double dv_x_mps = 0;                                  ///< sum of dv_x, age < impact window
  Eigen::Vector3d gravity_mps2 = Eigen::Vector3d::Zero();  ///< mean accel, age < tilt_window_s (0 if none)
  double gyro_quiet_radps = 0;   ///< mean |w|, age < quiet_window_s
  double accel_quiet_mps2 = 0;   ///< mean dyn_accel_norm, age < quiet_window_s
  int quiet_samples = 0;
  double gyro_before_radps = 0;  ///< mean |w|, quiet_window_s <= age < 2 quiet_window_s
  int before_samples = 0;
};

/** @brief The windows' statistics at stamp t [s] over samples (oldest first). */
ImuWindowStats windowStats(const std::deque<ImuWindowSample>& samples, double t_s, double impact_window_s,
                           const ImuCollisionConfig& c);

/** @brief The newest value of an input stream (the command, the odometry speed), dated t [s]. */
struct TimedValue {
  bool has = false;  ///< false until the first value
  double t_s = 0;
  double value = 0;
  /** @brief Take value v dated t [s]; a non-finite t or v is dropped (false) and the old value stays. */
  bool set(double t, double v) {
    if (!std::isfinite(t) || !std::isfinite(v)) return false;
    has = true;
    t_s = t;
    value = v;
    return true;
  }
};

/** @brief The command in force at stamp t and its direction. */
struct CommandInForce {
  double speed_mps = 0;  ///< the command, or 0 once older than cmd_timeout_s (or none)
  int dir = 0;           ///< sign of speed_mps when |speed_mps| >= min_cmd_speed_mps ("commanded to move")
};

/** @brief Command rule: the newest command [m/s] as in force at t [s]. */
CommandInForce commandInForce(const TimedValue& cmd_mps, double t_s, const ImuCollisionConfig& c);

/**
 * @brief Flip rule: *tilt_rad becomes the angle between the gravity estimate and +z (kept from before while
 *        |gravity| <= 1 m/s^2: free fall); flipped when it exceeds flip_tilt_rad.
 */
bool flipRule(const Eigen::Vector3d& gravity_mps2, const ImuCollisionConfig& c, double* tilt_rad);

/** @brief How long the odometry has stalled. */
struct StallTimer {
  bool running = false;
  double since_s = 0;
};

/**
 * @brief Stall rule (odometry): commanded to move (cmd.dir != 0), fresh odometry below stall_speed_ratio x
 *        |command| along the command, for stall_time_s. stall_speed_ratio 0 disables it.
 */
bool stallRule(const CommandInForce& cmd, bool odom_fresh, double odom_mps, double t_s,
               const ImuCollisionConfig& c, StallTimer* timer);

/**
 * @brief Quiet rule (IMU): commanded for a whole quiet window (active_for_s), the IMU quiet over it (mean
 *        |w| below quiet_gyro_radps and, if quiet_accel_mps2 > 0, gravity-free |a| below it; >= 3 samples)
 *        after moving over the window before (mean |w| above moving_gyro_radps, >= 3 samples, the command in
 *        force for both windows), or still quiet once reported (was_stuck). moving_gyro_radps 0: no drop
 *        needed. quiet_gyro_radps 0 disables it.
 */
bool quietRule(const CommandInForce& cmd, double active_for_s, const ImuWindowStats& w, bool was_stuck,
               const ImuCollisionConfig& c);

/** @brief The held impact. */
struct ImpactLatch {
  bool active = false;  ///< the impact rule held at the last sample
  int dir = 0;          ///< command direction of the held impact
  double until_s = -std::numeric_limits<double>::infinity();  ///< held at least until then
  double peak_mps2 = 0;  ///< largest gravity-free |a| while held
  double drop_mps = 0;   ///< largest speed drop while held
};

/**
 * @brief Impact rule: speed lost along the command, drop_mps = -dir x dv_x over the impact window, above
 *        impact_speed_drop_mps while commanded; held impact_hold_s after the last such sample, or while
 *        stuck (stalled or quiet), as long as the command keeps its direction. impact_speed_drop_mps 0
 *        disables it. Updates *latch (peak of dyn_accel_mps2 while held); returns latch->active.
 */
bool impactRule(const CommandInForce& cmd, double drop_mps, double dyn_accel_mps2, double t_s, bool stuck,
                const ImuCollisionConfig& c, ImpactLatch* latch);

/** @brief The event kind: flip beats impact beats stuck (stalled or quiet); NONE without any. */
ImuEventKind eventKind(bool flipped, bool impact, bool stuck);

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_RULES_HPP_
