// Standalone node: constructs the ROS class; bad parameters exit with status 1.
#include "badgr_drivers/imu_collision_detector.hpp"
#include "badgr_drivers/ros_util.hpp"

int main(int argc, char** argv) {
  return badgr_drivers::runNode<badgr_drivers::ImuCollisionDetector>(argc, argv, "imu_collision_detector");
}
