<?xml version="1.0"?>
<package format="2">
  <name>badgr_drivers</name>
  <version>0.1.0</version>
  <description>C++ self-supervised event detectors (LIDAR collision, IMU collision/stuck/flip, IMU bumpiness) as nodelets, and adapters for a real Clearpath Jackal.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>badgr_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <build_depend>pybind11-dev</build_depend>  <!-- the cores for Python (badgr_drivers._cores) -->
  <exec_depend>python3-numpy</exec_depend>   <!-- badgr_drivers._cores takes scans as numpy arrays -->
  <exec_depend>python3-yaml</exec_depend>    <!-- badgr_drivers.params reads the thresholds and profiles -->
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-rospkg-modules</exec_depend>
  <exec_depend>rosgraph</exec_depend>        <!-- relabel_supervisor: the master's system state -->
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>topic_tools</exec_depend>
  <!-- badgr_sim only records the test bags (scripts/record_test_bags.py). -->
  <test_depend>badgr_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>std_srvs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
