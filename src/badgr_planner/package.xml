<?xml version="1.0"?>
<package format="2">
  <name>badgr_planner</name>
  <version>0.1.0</version>
  <description>C++ MPPI planner nodelet on LibTorch with the BADGR reward; learned, LIDAR and naive policies.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- Eigen (libeigen3-dev), GeographicLib (libgeographiclib-dev) and LibTorch (the venv's torch wheel)
       are installed by scripts/install; Debian's rosdep map has no keys for them. -->
  <depend>badgr_drivers</depend>       <!-- ros_util.hpp: the strict parameter loader both C++ shells use -->
  <depend>badgr_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>       <!-- planner_inputs: planning steps from an episode bag -->
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-rospkg-modules</exec_depend>   <!-- planner_inputs: the shipped model's path -->
  <exec_depend>python3-torch-pip</exec_depend>   <!-- reference.py: the Python reference planner -->
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-rospkg-modules</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
