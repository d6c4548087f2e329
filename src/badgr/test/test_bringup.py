#!/usr/bin/env python3
"""Bringup checks that need a built and sourced workspace."""
import os
import subprocess
import unittest

import rospkg
import rostest
from roslib.packages import find_resource

LAUNCH_FILES = sorted(
    f for f in os.listdir(os.path.join(rospkg.RosPack().get_path("badgr"), "launch"))
    if f.endswith(".launch"))


class TestBringup(unittest.TestCase):
    def test_launch_files_exist(self):
        self.assertIn("sim.launch", LAUNCH_FILES)

    def test_roslaunch_resolves_every_launch_file(self):
        for name in LAUNCH_FILES:
            found = find_resource("badgr", name)
            self.assertTrue(found, "roslaunch cannot find badgr/%s" % name)
            # `roslaunch --files` resolves the file and every include without starting anything.
            out = subprocess.run(["roslaunch", "--files", "badgr", name],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=30)
            self.assertEqual(out.returncode, 0, "%s: %s" % (name, out.stderr))
            self.assertTrue(any(line.endswith(name) for line in out.stdout.splitlines()), out.stdout)

    def test_collect_launch_resolves_for_sim_and_jackal(self):
        # the nodes, parameters and recorder arguments of collect.launch per robot, without starting it
        def roslaunch(*args):
            out = subprocess.run(["roslaunch"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 text=True, timeout=60)
            return out.returncode, out.stdout
        rc, out = roslaunch("--nodes", "badgr", "collect.launch")
        self.assertEqual(rc, 0, out)
        nodes = set(out.split())
        self.assertTrue({"/sim", "/collector", "/recorder", "/lidar_collision_detector",
                         "/bumpiness_labeller"} <= nodes, nodes)
        rc, out = roslaunch("--nodes", "badgr", "collect.launch", "robot:=jackal", "detector:=imu")
        self.assertEqual(rc, 0, out)
        nodes = set(out.split())
        self.assertNotIn("/sim", nodes)
        self.assertTrue({"/relay_scan", "/relay_image", "/imu_collision_detector", "/collector",
                         "/recorder"} <= nodes, nodes)
        # The real robot: flips wait for an operator; no sim ground truth in the bags.
        rc, out = roslaunch("--dump-params", "badgr", "collect.launch", "robot:=jackal")
        self.assertIn("/collector/robot: jackal", out)
        rc, out = roslaunch("--args", "/recorder", "badgr", "collect.launch", "robot:=jackal")
        self.assertEqual(rc, 0, out)
        self.assertNotIn("sim/ground_truth/state", out)
        self.assertIn("camera/image_raw", out)
        rc, out = roslaunch("--args", "/recorder", "badgr", "collect.launch")
        self.assertIn("sim/ground_truth/state", out)
        rc, out = roslaunch("--nodes", "badgr", "collect.launch", "record:=false")
        self.assertNotIn("/recorder", out.split())
        # robot is a profile name (sim, jackal, generic) or a profile file: anything else is a missing file
        rc, out = roslaunch("--nodes", "badgr", "collect.launch", "robot:=husky")
        self.assertNotEqual(rc, 0)
        self.assertIn("file does not exist [husky]", out)

    def test_messages_generated(self):
        from badgr_msgs.msg import Bumpiness, Collision, CollectorStatus, Heading, Plan  # noqa: F401
        from badgr_msgs.srv import SetGoal, SetGoalRequest
        req = SetGoalRequest(latitude_deg=37.915021, longitude_deg=-122.334439)
        self.assertAlmostEqual(req.latitude_deg, 37.915021)
        self.assertEqual(Collision.SOURCE_IMU, 1)
        self.assertIn("float32 nearest_range_m", Collision._full_text)
        self.assertTrue(SetGoal._type == "badgr_msgs/SetGoal")

    def test_rosmsg_show(self):
        for m in ("Collision", "Bumpiness", "Heading", "CollectorStatus", "Plan"):
            out = subprocess.run(["rosmsg", "show", "badgr_msgs/" + m], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True, timeout=30)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("std_msgs/Header header", out.stdout)


if __name__ == "__main__":
    rostest.rosrun("badgr", "bringup", TestBringup)
