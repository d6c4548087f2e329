<?xml version="1.0"?>
<package format="2">
  <name>badgr_sim</name>
  <version>0.1.0</version>
  <description>Simulated Clearpath Jackal in MuJoCo: urban and off-road world generator and a node that publishes what a real Jackal publishes.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>badgr_msgs</exec_depend>
  <exec_depend>python3-mujoco-pip</exec_depend>   <!-- the venv's pinned mujoco (scripts/requirements.txt) -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>badgr_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
