#!/usr/bin/env python3
"""Checks that detectors with invalid parameters refuse to start with a clear message (bad_config.test)."""
import os
import subprocess
import threading
import unittest

import rospy
import rostest
from badgr_msgs.msg import Bumpiness
from nodelet.srv import NodeletList, NodeletLoad
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu


class BadConfigTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_config_checker')
        cls.lock = threading.Lock()
        cls.logs, cls.bumps = [], []
        rospy.Subscriber('/rosout', Log, lambda m: cls._add(cls.logs, m), queue_size=1000)
        rospy.Subscriber('events/bumpiness', Bumpiness, lambda m: cls._add(cls.bumps, m), queue_size=10)
        cls.imu_pub = rospy.Publisher('imu/data', Imu, queue_size=10)
        rospy.wait_for_service('/manager/load_nodelet', 30.0)
        rospy.wait_for_service('/manager/list', 30.0)

    @classmethod
    def _add(cls, lst, m):
        with cls.lock:
            lst.append(m)

    def fatal(self, text):
        with self.lock:
            return any(m.level == Log.FATAL and 'refusing to start' in m.msg and text in m.msg
                       for m in self.logs)

    def wait(self, cond, timeout_s, what):
        deadline = rospy.get_time() + timeout_s
        while not cond():
            self.assertLess(rospy.get_time(), deadline, 'timed out waiting for ' + what)
            m = Imu()
            m.header.stamp = rospy.Time.now()
            m.linear_acceleration.z = 9.81
            self.imu_pub.publish(m)
            rospy.sleep(0.01)

    def test_1_bad_nodelets_fail_to_load(self):
        load = rospy.ServiceProxy('/manager/load_nodelet', NodeletLoad)
        cases = [('/bad_lidar', 'badgr_drivers/LidarCollisionDetector', 'trip_distance_m', -0.5,
                  'trip_distance_m must be in [0, 5]'),
                 ('/bad_imu', 'badgr_drivers/ImuCollisionDetector', 'publish_rate_hz', 0.0,
                  'publish_rate_hz must be in [0.1, 1000]'),
                 ('/bad_bump', 'badgr_drivers/BumpinessLabeller', 'threshold_radps', 'high',
                  'threshold_radps is not a number')]
        for name, typ, param, value, text in cases:
            rospy.set_param(name + '/' + param, value)
            # Retry until the FATAL reaches us: the manager's /rosout link may not be up at the first try.
            deadline = rospy.get_time() + 20.0
            while not self.fatal(text):
                self.assertLess(rospy.get_time(), deadline, 'no FATAL "refusing to start: ... %s"' % text)
                try:
                    ok = load(name=name, type=typ, remap_source_args=[], remap_target_args=[], my_argv=[],
                              bond_id='').success
                except rospy.ServiceException:
                    ok = False  # the exception from onInit comes back as a failed service call
                self.assertFalse(ok, '%s loaded despite %s = %r' % (name, param, value))
                retry = rospy.get_time() + 1.0
                while not self.fatal(text) and rospy.get_time() < retry:
                    rospy.sleep(0.01)
        listed = rospy.ServiceProxy('/manager/list', NodeletList)().nodelets
        self.assertIn('/good_bumpiness', listed)
        for name, _, _, _, _ in cases:
            self.assertNotIn(name, listed)
        # The good nodelet in the same manager still works.
        with self.lock:
            n0 = len(self.bumps)
        self.wait(lambda: len(self.bumps) > n0, 10.0, 'the good BumpinessLabeller to keep publishing')

    def test_2_bad_node_exits_with_status_1(self):
        env = dict(os.environ)
        proc = subprocess.run(['rosrun', 'badgr_drivers', 'lidar_collision_detector', '__name:=bad_node',
                               '_min_cluster_beams:=0'], env=env, capture_output=True, text=True, timeout=30)
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
        self.assertIn('refusing to start', proc.stdout + proc.stderr)
        self.assertIn('min_cluster_beams must be in [1, 10000], got 0', proc.stdout + proc.stderr)


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'bad_config_checker', BadConfigTest)
