// Standalone node: constructs the ROS class; bad parameters exit with status 1.
#include "badgr_drivers/bumpiness_labeller.hpp"
#include "badgr_drivers/ros_util.hpp"

int main(int argc, char** argv) {
  return badgr_drivers::runNode<badgr_drivers::BumpinessLabeller>(argc, argv, "bumpiness_labeller");
}
