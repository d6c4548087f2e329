#!/usr/bin/env python3
"""Checker of plan_image.test: feeds image, CameraInfo and Plan until an annotated image comes back."""
import math
import sys
import unittest

import numpy as np
import rospy
import rostest
from badgr_msgs.msg import Plan
from sensor_msgs.msg import CameraInfo, Image


class PlanImageTest(unittest.TestCase):
    def test_path_drawn_on_the_centre_column(self):
        got = []
        rospy.Subscriber("planner/plan_image", Image, got.append)
        pub_img = rospy.Publisher("camera/image_raw", Image, queue_size=1)
        pub_info = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=1)
        pub_plan = rospy.Publisher("planner/plan", Plan, queue_size=1)
        stamp = rospy.Time(100, 0)
        img = Image(height=120, width=160, encoding="rgb8", step=480, data=bytes(120 * 160 * 3))
        img.header.stamp = stamp
        img.header.frame_id = "camera_optical_frame"
        # the sim camera: fovy 90 deg at 160 x 120 -> fx = fy = 60, cx = 80, cy = 60
        info = CameraInfo(height=120, width=160, K=[60, 0, 80, 0, 60, 60, 0, 0, 1], D=[0.0] * 5)
        plan = Plan(position_x_m=[1.0 * (k + 1) for k in range(8)], position_y_m=[0.0] * 8,
                    collision_prob=[0.0] * 8, bumpy_prob=[0.0] * 8)
        plan.header.stamp = stamp
        t0 = rospy.get_time()
        deadline = t0 + 60.0       # a guard, not a pace: the node's start-up is slow on a loaded machine
        while not got and rospy.get_time() < deadline and not rospy.is_shutdown():
            pub_info.publish(info)
            pub_img.publish(img)
            rospy.sleep(0.05)
            pub_plan.publish(plan)
            rospy.sleep(0.2)
        self.assertTrue(got, "no planner/plan_image")
        sys.stderr.write("plan_image_check: first annotated image after %.1f s\n" % (rospy.get_time() - t0))
        out = got[0]
        self.assertEqual(out.header.stamp, stamp)
        a = np.frombuffer(out.data, np.uint8).reshape(120, 160, 3)
        # the first step, 1 m ahead of base_link (0.75 m ahead of the lens, 0.238 m above the ground):
        # v = 60 + 60 tan(atan(0.238 / 0.75) - 8 deg) = 70.8 px on column 80; green (collision 0)
        v = 60 + 60 * math.tan(math.atan(0.238 / 0.75) - math.radians(8.0))
        self.assertGreater(int(a[int(round(v)), 80, 1]), 100)
        self.assertEqual(int(a[10, 10].sum()), 0)           # the sky corner untouched


if __name__ == "__main__":
    rospy.init_node("plan_image_check")
    rostest.rosrun("badgr_eval", "plan_image_check", PlanImageTest, sys.argv)
