#!/usr/bin/env python3
"""rostest checker: policy badgr refuses, at run time, a camera that is not its model's.

The shipped model.pt beside a model.json that says fisheye (170 deg); planner_node started by the checker
(its log read whole) with synthetic inputs: 96 x 128 rgb8 images, odometry, fix, heading and a
CameraInfo. With distortion_model plumb_bob (a pinhole camera) it logs one ERROR naming both cameras, stops
with the reason in every Plan and never commands motion; with equidistant (the fisheye) it drives.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Heading, Plan
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from refusal_checker import LIMITS, PKG, planner_exe   # beside this file: the planner_node runs' own
from sensor_msgs.msg import CameraInfo, Image, NavSatFix, NavSatStatus

LAT0, LON0 = 37.915021, -122.334439


class Camera:
    """Publishes the inputs of policy badgr in namespace ns at 10 Hz, CameraInfo with distortion_model."""

    def __init__(self, ns, distortion_model):
        self.pub = {'image': rospy.Publisher(ns + '/camera/image_raw', Image, queue_size=1),
                    'info': rospy.Publisher(ns + '/camera/camera_info', CameraInfo, queue_size=1),
                    'odom': rospy.Publisher(ns + '/odometry/filtered', Odometry, queue_size=1),
                    'fix': rospy.Publisher(ns + '/navsat/fix', NavSatFix, queue_size=1),
                    'heading': rospy.Publisher(ns + '/compass/heading', Heading, queue_size=1)}
        self.distortion_model = distortion_model
        self.done = False
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def run(self):
        rate = rospy.Rate(10)
        img = Image(height=96, width=128, encoding='rgb8', step=128 * 3, data=bytes(96 * 128 * 3))
        while not self.done and not rospy.is_shutdown():
            now = rospy.Time.now()
            img.header.stamp = now
            info = CameraInfo(height=96, width=128, distortion_model=self.distortion_model)
            info.header.stamp = now
            o = Odometry()
            o.header.stamp = now
            o.pose.pose.orientation.w = 1.0
            f = NavSatFix(latitude=LAT0, longitude=LON0)
            f.header.stamp = now
            f.status.status = NavSatStatus.STATUS_FIX
            h = Heading(heading_rad=0.0)
            h.header.stamp = now
            for k, m in (('image', img), ('info', info), ('odom', o), ('fix', f), ('heading', h)):
                self.pub[k].publish(m)
            rate.sleep()


class PlannerCamera(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('planner_camera_checker')
        cls.dir = tempfile.mkdtemp(prefix='badgr_planner_camera_')
        os.symlink(os.path.join(PKG, 'models', 'default', 'model.pt'), os.path.join(cls.dir, 'model.pt'))
        meta = json.load(open(os.path.join(PKG, 'models', 'default', 'model.json')))
        meta['camera'] = {'model': 'fisheye', 'fov_deg': 170}
        json.dump(meta, open(os.path.join(cls.dir, 'model.json'), 'w'))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def drive(self, ns, distortion_model, until):
        """planner_node in ns fed with the camera; returns (cmd_vel messages, Plans, its output) once
        until(cmds, plans) holds (or 60 s)."""
        cmds, plans = [], []
        subs = [rospy.Subscriber(ns + '/cmd_vel', Twist, cmds.append),
                rospy.Subscriber(ns + '/planner/plan', Plan, plans.append)]
        cam = Camera(ns, distortion_model)
        log = tempfile.TemporaryFile(mode='w+')
        goal_lat = LAT0 + 20.0 / 110940.0   # 20 m north
        p = subprocess.Popen([planner_exe(), '__name:=planner', '__ns:=' + ns, '_policy:=badgr',
                              '_model:=%s/model.pt' % self.dir, '_num_samples:=64', '_num_threads:=1',
                              '_goal:=%.9f,%.9f' % (goal_lat, LON0)] + list(LIMITS),
                             stdout=log, stderr=subprocess.STDOUT)
        try:
            deadline = time.monotonic() + 60.0
            while time.monotonic() < deadline and p.poll() is None and not until(cmds, plans):
                time.sleep(0.1)
        finally:
            p.terminate()
            p.wait(timeout=20)
            cam.done = True
            for s in subs:
                s.unregister()
        log.seek(0)
        return cmds, plans, log.read()

    def test_a_pinhole_camera_is_refused_for_a_fisheye_model(self):
        cmds, plans, out = self.drive(
            '/pinhole', 'plumb_bob',
            lambda c, p: sum('camera mismatch' in m.stop_reason for m in p) >= 8)
        refused = [m for m in plans if 'camera mismatch' in m.stop_reason]
        self.assertGreaterEqual(len(refused), 8, out)
        reason = refused[0].stop_reason
        self.assertIn('trained on a fisheye camera (170 deg)', reason)
        self.assertIn("distortion_model 'plumb_bob' (pinhole)", reason)
        self.assertTrue(all(m.state == Plan.STATE_STOPPED for m in refused))
        # never any motion: every command the planner sent is zero, and no Plan was a planning one
        self.assertTrue(cmds, out)
        self.assertTrue(all(c.linear.x == 0.0 and c.angular.z == 0.0 for c in cmds), cmds)
        self.assertFalse([m for m in plans if m.state == Plan.STATE_PLANNING])
        # one ERROR line, naming both cameras
        errors = [line for line in out.splitlines() if 'ERROR' in line and 'camera' in line]
        self.assertEqual(len(errors), 1, out)
        self.assertIn('fisheye', errors[0])
        self.assertIn('pinhole', errors[0])

    def test_the_models_camera_drives(self):
        cmds, plans, out = self.drive('/fisheye', 'equidistant',
                                      lambda c, p: any(m.linear.x > 0.0 for m in c))
        self.assertTrue([c for c in cmds if c.linear.x >= 0.75], out)
        self.assertFalse([m for m in plans if 'camera' in m.stop_reason and 'mismatch' in m.stop_reason])


if __name__ == '__main__':
    rostest.rosrun('badgr_planner', 'planner_camera', PlannerCamera, sys.argv)
