cmake_minimum_required(VERSION 3.10)
project(badgr_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

# badgr_msgs.ports: the free-port helper of every package that starts a private ROS master
catkin_python_setup()

add_message_files(
  FILES
  Bumpiness.msg
  CollectorStatus.msg
  Collision.msg
  Heading.msg
  LockstepTick.msg
  Plan.msg
  SimGroundTruth.msg
)
add_service_files(
  FILES
  ResetRobot.srv
  SetGoal.srv
  StepSim.srv
)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)
