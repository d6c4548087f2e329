#include "badgr_planner/planner_ros.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner");
  try {
    badgr_planner::PlannerRos planner(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("planner refuses to start: %s", e.what());
    // Also on stderr directly: the process exits at once, before rosout could deliver the message.
    std::fprintf(stderr, "planner refuses to start: %s\n", e.what());
    return 1;
  }
  return 0;
}
