<?xml version="1.0"?>
<package format="2">
  <name>badgr_learning</name>
  <version>0.1.0</version>
  <description>Random-walk collector, rosbag to dataset export, the BADGR predictive model, training and TorchScript export.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
