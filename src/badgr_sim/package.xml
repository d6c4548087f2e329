<?xml version="1.0"?>
<package format="2">
  <name>badgr_sim</name>
  <version>0.1.0</version>
  <description>Simulated Clearpath Jackal in MuJoCo: urban and off-road world generator and a node that publishes what a real Jackal publishes.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
