<?xml version="1.0"?>
<package format="2">
  <name>badgr_eval</name>
  <version>0.1.0</version>
  <description>Experiment runner of the BADGR stack: episodes of navigate.launch on simulated worlds,
    per-episode records, summaries in the paper's shape, figures, a start/goal pair generator,
    the self-improvement loop (improve) and the planned path drawn into the camera image (plan_image).</description>
  <maintainer email="dev@badgr.invalid">BADGR developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>badgr</exec_depend>
  <exec_depend>badgr_drivers</exec_depend>   <!-- plan_image.launch: the profile's camera; model_checks: the bumpiness labeller -->
  <exec_depend>badgr_learning</exec_depend>
  <exec_depend>badgr_msgs</exec_depend>
  <exec_depend>badgr_planner</exec_depend>
  <exec_depend>badgr_sim</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>python3-rospkg-modules</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>python3-h5py</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <exec_depend>python3-scipy</exec_depend>   <!-- compare: McNemar's exact test -->
  <exec_depend>python3-torch-pip</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
</package>
