/**
 * @file publish_grid.hpp
 * @brief ROS-free decimation of the detectors: when a stream of samples publishes at a rate of sample
 *        time, and which IMU collision state a message carries.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_PUBLISH_GRID_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_PUBLISH_GRID_HPP_

#include <cmath>
#include <string>

#include "badgr_drivers/core/imu_collision.hpp"

namespace badgr_drivers {

/**
 * @brief A message is due on the first sample and on the first sample at or after each boundary k / rate
 *        of sample time (20 Hz: 12.35, 12.40, ... s), so the output rate follows the stamps, not the wall
 *        clock, and a faster input only thins out.
 */
class PublishGrid {
 public:
  explicit PublishGrid(double rate_hz = 20.0) { setRate(rate_hz); }

  /** @brief "" if rate_hz (publish_rate_hz) is in [0.1, 1000] Hz, else why not. */
  static std::string rateError(double rate_hz) {
    if (std::isfinite(rate_hz) && rate_hz >= 0.1 && rate_hz <= 1000.0) return "";
    return "publish_rate_hz must be in [0.1, 1000], got " + std::to_string(rate_hz);
  }

  void setRate(double rate_hz) { period_s_ = 1.0 / rate_hz; }
  double period() const { return period_s_; }

  /** @brief True if a message goes out for the sample stamped t_s; then the next boundary is set. */
  bool due(double t_s) {
    if (has_next_ && t_s < next_s_) return false;
    next_s_ = (std::floor(t_s / period_s_) + 1.0) * period_s_;
    has_next_ = true;
    return true;
  }

  /** @brief After a clock jump back: the next sample is due. */
  void reset() { has_next_ = false; }

 private:
  double period_s_ = 0.05;
  double next_s_ = 0.0;
  bool has_next_ = false;
};

/**
 * @brief The IMU collision state a decimated message carries: the most severe state since the last message
 *        (a collision beats none; between collisions the higher kind: impact < stuck < flip), so an impact
 *        held for less than one period is never lost, dated by the newest sample.
 */
class SeverestSince {
 public:
  /** @brief Every result of the detector, in order. */
  void offer(const ImuCollisionResult& r) {
    if (!has_ || (r.collision && !pending_.collision) ||
        (r.collision && static_cast<int>(r.kind) > static_cast<int>(pending_.kind))) {
      pending_ = r;
      has_ = true;
    }
  }

  /** @brief The message for `latest` (offered last): the pending collision if any, else latest; stamped
   *         latest.stamp_s. Starts a new period. */
  ImuCollisionResult take(const ImuCollisionResult& latest) {
    ImuCollisionResult out = has_ && pending_.collision ? pending_ : latest;
    out.stamp_s = latest.stamp_s;
    has_ = false;
    return out;
  }

  void reset() { has_ = false; }

 private:
  ImuCollisionResult pending_;
  bool has_ = false;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_PUBLISH_GRID_HPP_
