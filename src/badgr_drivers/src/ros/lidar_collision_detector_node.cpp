// Standalone node: constructs the ROS class; bad parameters exit with status 1.
#include "badgr_drivers/lidar_collision_detector.hpp"
#include "badgr_drivers/ros_util.hpp"

int main(int argc, char** argv) {
  return badgr_drivers::runNode<badgr_drivers::LidarCollisionDetector>(argc, argv,
                                                                      "lidar_collision_detector");
}
