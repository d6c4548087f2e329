#!/usr/bin/env python3
"""rostest: the sim node's fisheye camera topics (sim_fisheye_camera.test): camera_info of r = f theta at
160x120 and 170 degrees, and an image with the image circle."""
import math
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image


class TestSimFisheyeCamera(unittest.TestCase):
    def test_camera_info_and_image_circle(self):
        rospy.init_node("sim_fisheye_camera_test")
        info = rospy.wait_for_message("camera/camera_info", CameraInfo, timeout=40.0)
        f = 80.0 / math.radians(85.0)
        self.assertEqual((info.width, info.height), (160, 120))
        self.assertEqual(info.distortion_model, "equidistant")
        self.assertEqual(list(info.D), [0.0] * 4)
        np.testing.assert_allclose(info.K, [f, 0, 80, 0, f, 60, 0, 0, 1], rtol=0, atol=1e-9)
        np.testing.assert_allclose(info.P, [f, 0, 80, 0, 0, f, 60, 0, 0, 0, 1, 0], rtol=0, atol=1e-9)
        self.assertEqual(info.header.frame_id, "camera_optical_frame")
        msg = rospy.wait_for_message("camera/image_raw", Image, timeout=20.0)
        self.assertEqual((msg.width, msg.height, msg.encoding, msg.step), (160, 120, "rgb8", 480))
        img = np.frombuffer(msg.data, np.uint8).reshape(120, 160, 3)
        for v, u in ((0, 0), (0, 159), (119, 0), (119, 159)):      # 106 deg off axis: outside the circle
            self.assertFalse(img[v, u].any())
        self.assertTrue(img[60, 1].any() and img[60, 158].any())    # 85 deg: the circle's edge
        self.assertGreater(img.mean(), 40.0)


if __name__ == "__main__":
    rostest.rosrun("badgr_sim", "sim_fisheye_camera", TestSimFisheyeCamera)
