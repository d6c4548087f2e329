<?xml version="1.0"?>
<package format="2">
  <name>badgr_learning</name>
  <version>0.1.0</version>
  <description>Random-walk collector, rosbag to dataset export, the BADGR predictive model, training and
    TorchScript export.</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>badgr_drivers</exec_depend>   <!-- the robot profiles (config/robots/) the collector and export read; generate its detectors (badgr_drivers.cores) -->
  <exec_depend>badgr_msgs</exec_depend>
  <exec_depend>badgr_planner</exec_depend>   <!-- libbadgr_planner_ops: the operator badgr::action_lstm that model.pt (PlanningModule) calls, to export and load it -->
  <exec_depend>badgr_sim</exec_depend>   <!-- generate runs the simulator in-process -->
  <exec_depend>genpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>nodelet</exec_depend>   <!-- the collector's start gate asks the detectors' manager what it has loaded -->
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslz4</exec_depend>
  <exec_depend>python3-h5py</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg-modules</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-torch-pip</exec_depend>   <!-- the venv's pinned torch (scripts/requirements.txt) -->
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
