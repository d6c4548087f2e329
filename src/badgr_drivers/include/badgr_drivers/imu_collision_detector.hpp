/**
 * @file imu_collision_detector.hpp
 * @brief ROS shell of the IMU collision detector: imu/data, odometry/filtered, cmd_vel -> events/collision.
 */
#ifndef BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP
#define BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP

#include <mutex>
#include <string>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers
{

/** @brief Publishes badgr_msgs/Collision (SOURCE_IMU) at publish_rate_hz, collision true or false. */
class ImuCollisionDetector
{
public:
  /** @throws std::invalid_argument on invalid parameters (the caller refuses to start). */
  ImuCollisionDetector(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read and validate the parameters of pnh; publish_rate_hz goes to *rate_hz. */
  static ImuCollisionConfig readConfig(const ros::NodeHandle& pnh, double* rate_hz);

private:
  void imuCallback(const sensor_msgs::Imu::ConstPtr& msg);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent&);

  std::mutex mutex_;
  ImuCollision core_;
  WarnOnce warn_;
  std::string frame_id_;
  ros::Publisher pub_;
  ros::Subscriber imu_sub_, odom_sub_, cmd_sub_;
  ros::Timer timer_;
};

}  // namespace badgr_drivers

#endif  // BADGR_DRIVERS_IMU_COLLISION_DETECTOR_HPP
