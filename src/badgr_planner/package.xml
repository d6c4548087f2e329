<?xml version="1.0"?>
<package format="2">
  <name>badgr_planner</name>
  <version>0.1.0</version>
  <description>C++ MPPI planner nodelet on LibTorch with the BADGR reward; learned, LIDAR and naive policies.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
