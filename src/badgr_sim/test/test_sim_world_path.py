#!/usr/bin/env python3
"""rostest: the sim loaded the relatively given world file (its start pose (-2.5, 1.5) differs from the
generated wall world's (0, 0))."""
import unittest

import rospy
import rostest
from badgr_msgs.msg import SimGroundTruth


class TestSimWorldPath(unittest.TestCase):
    def test_start_pose_is_the_files(self):
        rospy.init_node("sim_world_path_test")
        msg = rospy.wait_for_message("sim/ground_truth/state", SimGroundTruth, timeout=40.0)
        self.assertAlmostEqual(msg.pose.position.x, -2.5, delta=0.05)
        self.assertAlmostEqual(msg.pose.position.y, 1.5, delta=0.05)


if __name__ == "__main__":
    rostest.rosrun("badgr_sim", "sim_world_path", TestSimWorldPath)
