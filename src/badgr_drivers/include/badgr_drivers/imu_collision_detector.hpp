/**
 * @file imu_collision_detector.hpp
 * @brief ROS shell of the IMU collision detector: imu/data, odometry/filtered, cmd_vel -> events/collision.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP_

#include <badgr_drivers/ImuCollisionLiveConfig.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/core/publish_grid.hpp"
#include "badgr_drivers/detector_shell.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

/**
 * @brief Publishes badgr_msgs/Collision (SOURCE_IMU) at publish_rate_hz of IMU time, collision true or false.
 *
 * Publishing is driven by the IMU stamps (one message each time the stamp crosses the next 1/rate
 * boundary), so a bag replay gives the same messages however loaded the machine is, and an event that
 * starts and ends between two messages is still reported (the most severe state since the last message).
 */
class ImuCollisionDetector {
 public:
  /** @throws std::invalid_argument on invalid parameters (the caller refuses to start). */
  ImuCollisionDetector(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read and validate the parameters of pnh (defaults where unset). */
  static ImuCollisionConfig readConfig(const ros::NodeHandle& pnh);

 private:
  void addSample(const ImuSample& s);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void publish(const ImuCollisionResult& r);

  std::mutex mutex_;
  ImuCollision core_;
  WarnOnce warn_;
  std::unique_ptr<ImuFeed> imu_;
  ros::Publisher pub_;
  ros::Subscriber odom_sub_, cmd_sub_;
  SeverestSince severest_;  // the most severe state since the last message
  LiveConfig<ImuCollisionLiveConfig> live_;  // last: its callback uses the members above
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP_
