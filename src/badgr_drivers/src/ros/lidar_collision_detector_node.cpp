// Standalone node: constructs the ROS class; bad parameters exit with status 1.
#include <ros/ros.h>

#include <exception>
#include <iostream>

#include "badgr_drivers/lidar_collision_detector.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "lidar_collision_detector");
  try {
    badgr_drivers::LidarCollisionDetector node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("refusing to start: %s", e.what());
    // Debian's rosconsole (log4cxx) writes asynchronously and may lose the line at exit: say it directly too.
    std::cerr << "refusing to start: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
