<?xml version="1.0"?>
<package format="2">
  <name>badgr_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the BADGR stack: events, headings, collector status, plans, goals.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
