/**
 * @file bumpiness.hpp
 * @brief ROS-free bumpiness labeller: mean roll/pitch-rate magnitude over a sliding time window.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_BUMPINESS_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_BUMPINESS_HPP_

#include <cstddef>
#include <deque>
#include <string>

#include "badgr_drivers/core/imu_frame.hpp"
#include "badgr_drivers/core/stamp_guard.hpp"

namespace badgr_drivers {

/** @brief Parameters of the bumpiness labeller (units in the names). */
struct BumpinessConfig {
  double window_s = 0.5;         ///< sliding window length (two label steps of the dataset)
  double threshold_radps = 0.1;  ///< bumpy when the window mean of |(wx, wy)| exceeds this
  /// Fewer samples in the window: not labelled bumpy (stale / starting). Sized by time: at a measured IMU
  /// rate whose window cannot hold this many, the window's capacity (window_s x rate) is required instead.
  int min_samples = 5;
  double jump_back_s = 1.0;      ///< a stamp this much older than the newest resets the window

  std::string validate() const;

  /** @brief f(name, &BumpinessConfig::field) for each ROS parameter (the shell's readConfig, the binding). */
  template <typename F>
  static void forEachParam(F&& f) {
    f("window_s", &BumpinessConfig::window_s);
    f("threshold_radps", &BumpinessConfig::threshold_radps);
    f("min_samples", &BumpinessConfig::min_samples);
    f("jump_back_s", &BumpinessConfig::jump_back_s);
  }
};

/** @brief One bumpiness figure. */
struct BumpinessResult {
  bool bumpy = false;              ///< angular_speed_radps > threshold and enough samples
  double angular_speed_radps = 0;  ///< mean |(wx, wy)| over the window (0 when empty)
  std::size_t samples = 0;         ///< samples in the window
  std::size_t required_samples = 0;  ///< samples needed to label: min(min_samples, window capacity)
  double rate_hz = 0;              ///< measured IMU rate (0 until known)
  bool rate_limited = false;       ///< the window cannot hold min_samples at rate_hz (required lowered)
  double newest_stamp_s = 0;       ///< stamp of the newest sample (0 if none yet)
};

/** @brief Sliding-window bumpiness labeller. */
class Bumpiness {
 public:
  /** @throws std::invalid_argument on an invalid config. */
  explicit Bumpiness(const BumpinessConfig& config);

  /**
   * @brief Add one IMU angular velocity sample [rad/s] stamped t [s].
   * @return the stamp verdict; OUT_OF_ORDER / NOT_FINITE samples are dropped, JUMP_BACK clears the window
   *         first. Non-finite rates are dropped too (reported as NOT_FINITE).
   */
  StampVerdict addSample(double t_s, double wx_radps, double wy_radps);

  /** @brief Label of the window ending at the newest sample. */
  BumpinessResult result() const;

  const BumpinessConfig& config() const { return config_; }
  /** @brief Replace the config (validated; throws std::invalid_argument). */
  void setConfig(const BumpinessConfig& config);

 private:
  struct Sample {
    double t_s;
    double rate_radps;
  };
  void evict();

  BumpinessConfig config_;
  StampGuard guard_;
  std::deque<Sample> window_;
  RateEstimator rate_;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_BUMPINESS_HPP_
