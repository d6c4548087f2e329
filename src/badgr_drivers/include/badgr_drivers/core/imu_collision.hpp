/**
 * @file imu_collision.hpp
 * @brief ROS-free IMU collision detector: impact, stuck (commanded to move but the body does not) and flip.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_COLLISION_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_COLLISION_HPP_

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <string>

#include "badgr_drivers/core/imu_frame.hpp"
#include "badgr_drivers/core/imu_rules.hpp"
#include "badgr_drivers/core/stamp_guard.hpp"

namespace badgr_drivers {

/** @brief Parameters of the IMU collision detector (units in the names). */
struct ImuCollisionConfig {
  // Flip: gravity (mean specific force over tilt_window_s) far from the robot's +z axis.
  double flip_tilt_rad = 1.0471975511965976;  ///< 60 deg, the simulator's "flipped" definition
  double tilt_window_s = 0.5;                 ///< gravity estimate window
  // "Commanded to move".
  double min_cmd_speed_mps = 0.2;  ///< |commanded linear speed| at least this counts as moving
  double cmd_timeout_s = 1.0;      ///< a command older than this counts as zero (cmd_vel has no stamp)
  // Impact: a sudden drop of the body's speed along the commanded direction, from the accelerometer.
  double impact_window_s = 0.1;        ///< window over which the gravity-free x acceleration is integrated
  double impact_speed_drop_mps = 0.3;  ///< speed lost within the window that counts as an impact (0: off)
  double impact_hold_s = 1.0;          ///< impact reported this long, or while stuck, whichever is longer
  // Stuck from the IMU: commanded to move, but the angular velocity (and, if set, the linear acceleration)
  // has dropped: the robot pinned against a tree with its wheels spinning, which odometry reads as motion.
  double quiet_window_s = 1.0;      ///< window over which the IMU must stay quiet
  double quiet_gyro_radps = 0.06;   ///< mean |w| below this is quiet (0 disables the rule)
  double quiet_accel_mps2 = 0.0;    ///< mean gravity-free |a| below this is quiet (0: not read)
  double moving_gyro_radps = 0.15;  ///< the "drop": mean |w| over the window before above this (0: none)
  // Stuck from odometry: commanded to move but the measured speed stays far below it.
  double stall_speed_ratio = 0.3;  ///< |odometry speed| below ratio * |command| is stalled (0 disables)
  double stall_time_s = 0.7;       ///< stalled this long before reporting
  double odom_timeout_s = 0.5;     ///< older odometry disables the stall rule
  double jump_back_s = 1.0;        ///< an IMU stamp this much older than the newest resets the state

  std::string validate() const;

  /** @brief f(name, &ImuCollisionConfig::field) for each ROS parameter (the shell's readConfig, binding). */
  template <typename F>
  static void forEachParam(F&& f) {
    using C = ImuCollisionConfig;
    f("flip_tilt_rad", &C::flip_tilt_rad);
    f("tilt_window_s", &C::tilt_window_s);
    f("min_cmd_speed_mps", &C::min_cmd_speed_mps);
    f("cmd_timeout_s", &C::cmd_timeout_s);
    f("impact_window_s", &C::impact_window_s);
    f("impact_speed_drop_mps", &C::impact_speed_drop_mps);
    f("impact_hold_s", &C::impact_hold_s);
    f("quiet_window_s", &C::quiet_window_s);
    f("quiet_gyro_radps", &C::quiet_gyro_radps);
    f("quiet_accel_mps2", &C::quiet_accel_mps2);
    f("moving_gyro_radps", &C::moving_gyro_radps);
    f("stall_speed_ratio", &C::stall_speed_ratio);
    f("stall_time_s", &C::stall_time_s);
    f("odom_timeout_s", &C::odom_timeout_s);
    f("jump_back_s", &C::jump_back_s);
  }
};

/** @brief Kind of event (same numbering as badgr_msgs/Collision KIND_*). */
enum class ImuEventKind : std::uint8_t {
  NONE = 0,
  IMPACT = 2,
  STUCK = 3,
  FLIP = 4,
};

/** @brief State of the detector after the newest IMU sample. */
struct ImuCollisionResult {
  bool valid = false;  ///< false until the first IMU sample
  bool collision = false;
  ImuEventKind kind = ImuEventKind::NONE;
  double stamp_s = 0.0;          ///< stamp of the newest IMU sample
  double linear_accel_mps2 = 0;  ///< gravity-free |a|: peak while an impact is held, else quiet-window mean
  double speed_drop_mps = 0;     ///< speed lost along the command over the impact window (largest while held)
  double angular_speed_radps = 0;  ///< mean |w| over the quiet window
  double body_speed_mps = 0;       ///< newest odometry forward speed (NaN if stale / none)
  double commanded_speed_mps = 0;  ///< commanded forward speed in force (0 if timed out)
  double tilt_rad = 0;             ///< angle between the gravity estimate and +z
  bool impact = false;             ///< the impact rule holds
  bool stuck_quiet = false;        ///< the IMU-quiet stuck rule holds
  bool stalled = false;            ///< the odometry stall rule holds
  bool flipped = false;            ///< the flip rule holds
  double rate_hz = 0;              ///< measured IMU rate (0 until known)
  double impact_window_s = 0;      ///< impact window in use: impact_window_s, or two sample periods if longer
};

/** @brief Stateful IMU collision detector; feed it samples in stamp order. */
class ImuCollision {
 public:
  /** @throws std::invalid_argument on an invalid config. */
  explicit ImuCollision(const ImuCollisionConfig& config);

  /**
   * @brief Add an IMU sample: specific force [m/s^2] and angular velocity [rad/s] in base_link
   *        (x forward, z up: apply the ImuMounting first). Evaluates every rule at its stamp.
   * @return stamp verdict; OUT_OF_ORDER / NOT_FINITE (stamp or values) samples are dropped; JUMP_BACK resets
   *         every state first (commands and odometry too).
   */
  StampVerdict addImu(double t_s, const Eigen::Vector3d& accel_mps2, const Eigen::Vector3d& gyro_radps);
  /** @brief Commanded forward speed [m/s] received at t [s]. Non-finite values are dropped (false). */
  bool addCommand(double t_s, double linear_mps);
  /** @brief Measured forward speed [m/s] stamped t [s]. Non-finite values are dropped (false). */
  bool addOdometry(double t_s, double linear_mps);

  const ImuCollisionResult& result() const { return result_; }
  const ImuCollisionConfig& config() const { return config_; }
  /** @brief Replace the config (validated; throws std::invalid_argument); state is kept. */
  void setConfig(const ImuCollisionConfig& config);
  /** @brief Forget every sample, command and latch. */
  void reset();

 private:
  /** @brief Composes the rules of imu_rules.hpp at stamp t [s] into result_; dyn_norm: this sample's |a|. */
  void evaluate(double t_s, double dyn_norm);
  /** @brief Forget every sample, command and latch; the stamp guard is left to the caller. */
  void clearState();

  ImuCollisionConfig config_;
  StampGuard guard_;
  RateEstimator rate_;
  std::deque<ImuWindowSample> samples_;
  ImuCollisionResult result_;
  TimedValue cmd_mps_;   // newest command (receive time)
  TimedValue odom_mps_;  // newest odometry forward speed (its stamp)
  int active_dir_ = 0;         // sign of the active command, 0 if none
  double active_since_s_ = 0;  // when the current command direction became active
  StallTimer stall_;
  ImpactLatch impact_;
  double impact_window_s_ = 0.1;  // impact_window_s, widened to two sample periods at a slow IMU
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_COLLISION_HPP_
