/**
 * @file lidar_collision_detector.hpp
 * @brief ROS shell of the LIDAR collision detector: scan -> events/collision, one Collision per scan.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_LIDAR_COLLISION_DETECTOR_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_LIDAR_COLLISION_DETECTOR_HPP_

#include <badgr_drivers/LidarCollisionLiveConfig.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>
#include <mutex>
#include <string>

#include "badgr_drivers/core/lidar_collision.hpp"
#include "badgr_drivers/detector_shell.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

/** @brief Subscribes `scan`, publishes `events/collision` (badgr_msgs/Collision, SOURCE_LIDAR). */
class LidarCollisionDetector {
 public:
  /** @throws std::invalid_argument on invalid parameters (the caller refuses to start). */
  LidarCollisionDetector(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read and validate the parameters of pnh (defaults where unset). */
  static LidarCollisionConfig readConfig(const ros::NodeHandle& pnh);

 private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan);

  std::mutex mutex_;
  LidarCollision core_;
  WarnOnce warn_;
  std::string ns_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  LiveConfig<LidarCollisionLiveConfig> live_;  // last: its callback uses the members above
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_LIDAR_COLLISION_DETECTOR_HPP_
