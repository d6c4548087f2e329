/**
 * @file bumpiness_labeller.hpp
 * @brief ROS shell of the bumpiness labeller: imu/data -> events/bumpiness at publish_rate_hz.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_BUMPINESS_LABELLER_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_BUMPINESS_LABELLER_HPP_

#include <badgr_drivers/BumpinessLiveConfig.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "badgr_drivers/core/bumpiness.hpp"
#include "badgr_drivers/detector_shell.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

/**
 * @brief Publishes badgr_msgs/Bumpiness at publish_rate_hz of IMU time from a sliding window of samples
 *        (driven by the IMU stamps, like ImuCollisionDetector: deterministic on bag replay).
 */
class BumpinessLabeller {
 public:
  /** @throws std::invalid_argument on invalid parameters (the caller refuses to start). */
  BumpinessLabeller(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read and validate the parameters of pnh (defaults where unset). */
  static BumpinessConfig readConfig(const ros::NodeHandle& pnh);

 private:
  void addSample(const ImuSample& s);
  void publish();

  std::mutex mutex_;
  Bumpiness core_;
  WarnOnce warn_;
  std::unique_ptr<ImuFeed> imu_;
  ros::Publisher pub_;
  LiveConfig<BumpinessLiveConfig> live_;  // last: its callback uses the members above
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_BUMPINESS_LABELLER_HPP_
