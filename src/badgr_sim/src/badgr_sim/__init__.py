"""badgr_sim: a MuJoCo Jackal for the BADGR stack (no ROS imports in this library but its node's shell,
``ros_node``)."""
