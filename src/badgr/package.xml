<?xml version="1.0"?>
<package format="2">
  <name>badgr</name>
  <version>0.1.0</version>
  <description>Bringup for the BADGR stack: the user-facing launch files (collect, navigate, sim, record,
    relabel) and RViz configurations.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>badgr_drivers</exec_depend>
  <exec_depend>badgr_learning</exec_depend>
  <exec_depend>badgr_msgs</exec_depend>
  <exec_depend>badgr_planner</exec_depend>
  <exec_depend>badgr_sim</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>python3-yaml</exec_depend>   <!-- collect_many: the plan -->
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>   <!-- sim.launch gui:=true only -->
  <test_depend>geometry_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-rospkg-modules</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosservice</test_depend>   <!-- collect_util: `rosservice call` on the launch's master -->
  <test_depend>rostest</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
