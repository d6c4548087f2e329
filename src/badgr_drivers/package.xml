<?xml version="1.0"?>
<package format="2">
  <name>badgr_drivers</name>
  <version>0.1.0</version>
  <description>C++ self-supervised event detectors (LIDAR collision, IMU collision/stuck/flip, IMU bumpiness) as nodelets, and adapters for a real Clearpath Jackal.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
