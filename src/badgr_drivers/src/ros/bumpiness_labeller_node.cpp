// Standalone node: constructs the ROS class; bad parameters exit with status 1.
#include <ros/ros.h>

#include <exception>
#include <iostream>

#include "badgr_drivers/bumpiness_labeller.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bumpiness_labeller");
  try {
    badgr_drivers::BumpinessLabeller node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("refusing to start: %s", e.what());
    // Debian's rosconsole (log4cxx) writes asynchronously and may lose the line at exit: say it directly too.
    std::cerr << "refusing to start: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
