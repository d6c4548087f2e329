#!/usr/bin/env python3
"""rostest checker for the collector node alone: synthetic detectors, odometry and IMU, a fake sim/reset.

A unicycle in this checker integrates the collector's cmd_vel into odometry, so reset manoeuvres complete.
Every wait is on a condition with a time limit.
"""
import math
import os
import subprocess
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Bumpiness, Collision, CollectorStatus
from badgr_msgs.srv import ResetRobot, ResetRobotResponse
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

S = CollectorStatus


class Plant:
    """Fake robot + detectors at 20 Hz (wall time: this test runs without sim time)."""

    def __init__(self, prefix=""):
        self.lock = threading.Lock()
        self.collision = False
        self.flipped = False
        self.feeds = {"collision", "bumpiness", "odometry", "imu"}
        self.x = self.y = self.yaw = 0.0
        self.cmd = (0.0, 0.0)
        self.cmds = []            # (wall time, v, w)
        self.status = []          # CollectorStatus
        self.resets = []          # ResetRobot requests
        self.pub_col = rospy.Publisher(prefix + "events/collision", Collision, queue_size=5)
        self.pub_bump = rospy.Publisher(prefix + "events/bumpiness", Bumpiness, queue_size=5)
        self.pub_odom = rospy.Publisher(prefix + "odometry/filtered", Odometry, queue_size=5)
        self.pub_imu = rospy.Publisher(prefix + "imu/data", Imu, queue_size=5)
        rospy.Subscriber(prefix + "cmd_vel", Twist, self._on_cmd)
        rospy.Subscriber(prefix + "collector/status", CollectorStatus, self._on_status)
        rospy.Service(prefix + "sim/reset", ResetRobot, self._on_reset)
        self.thread = threading.Thread(target=self._loop, daemon=True)
        self.thread.start()

    def _on_cmd(self, msg):
        with self.lock:
            self.cmd = (msg.linear.x, msg.angular.z)
            self.cmds.append((time.monotonic(), msg.linear.x, msg.angular.z))

    def _on_status(self, msg):
        with self.lock:
            self.status.append(msg)

    def _on_reset(self, req):
        with self.lock:
            self.resets.append(req)
            self.flipped = False
            self.x, self.y, self.yaw = 5.0, 5.0, 0.0
        return ResetRobotResponse(success=True, message="placed", x_m=5.0, y_m=5.0, yaw_rad=0.0)

    def _loop(self):
        dt = 0.05
        rate = rospy.Rate(1.0 / dt)
        while not rospy.is_shutdown():
            with self.lock:
                v, w = self.cmd
                self.x += v * math.cos(self.yaw) * dt
                self.y += v * math.sin(self.yaw) * dt
                self.yaw += w * dt
                feeds = set(self.feeds)
                col, flipped = self.collision, self.flipped
                x, y, yaw = self.x, self.y, self.yaw
            now = rospy.Time.now()
            if "collision" in feeds:
                m = Collision(collision=col, source=Collision.SOURCE_LIDAR,
                              kind=Collision.KIND_CLOSE if col else Collision.KIND_NONE)
                m.header.stamp = now
                self.pub_col.publish(m)
            if "bumpiness" in feeds:
                m = Bumpiness(angular_speed_radps=0.01, threshold_radps=0.3, window_s=1.0, samples=100)
                m.header.stamp = now
                self.pub_bump.publish(m)
            if "odometry" in feeds:
                m = Odometry()
                m.header.stamp = now
                m.header.frame_id = "odom"
                m.pose.pose.position.x, m.pose.pose.position.y = x, y
                m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
                self.pub_odom.publish(m)
            if "imu" in feeds:
                m = Imu()
                m.header.stamp = now
                m.linear_acceleration.z = -9.81 if flipped else 9.81
                self.pub_imu.publish(m)
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                return

    def last_status(self):
        with self.lock:
            return self.status[-1] if self.status else None

    def wait_state(self, state, limit_s):
        """The first status in `state` published from now on, or the current one if already there."""
        end = time.monotonic() + limit_s
        with self.lock:
            i = max(len(self.status) - 1, 0)
        while time.monotonic() < end and not rospy.is_shutdown():
            with self.lock:
                seen = self.status[i:]
            for st in seen:
                if st.state == state:
                    return st
            time.sleep(0.02)
        st = self.last_status()
        raise AssertionError("state %d not reached in %.1f s (last: %s, %s)" % (
            state, limit_s, st.state_name if st else None, st.message if st else None))

    def cmds_since(self, t0):
        with self.lock:
            return [c for c in self.cmds if c[0] >= t0]


class TestCollectorNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("collect_node_check")
        cls.plant = Plant()

    def test_1_drive_collide_reset_stale_flip(self):
        p = self.plant
        p.wait_state(S.STATE_DRIVING, 20.0)
        t0 = time.monotonic()
        time.sleep(1.0)
        drive = p.cmds_since(t0)
        self.assertGreater(len(drive), 5)
        self.assertTrue(all(0.75 <= v <= 1.25 and -1.0 <= w <= 1.0 for _, v, w in drive), drive)
        # 20 Hz commands, each random-walk value held dt_s = 0.25 s = 5 ticks of the collector's timer.
        # Counted in received commands (one per tick), not in receipt times: on a loaded machine a ROS
        # timer's ticks come late and its grid re-anchors, so wall gaps stretch to whole ticks past 0.25 s,
        # and receipt jitters by tens of ms. A sample-and-hold bug changes every tick (runs of 1; a stalled
        # tick can make 2 or 3), a doubled hold gives runs of 10; the exact 5 ticks, a late first tick
        # included, is in the state-machine pytest.
        t0 = time.monotonic()
        time.sleep(2.0)
        drive = [c for c in p.cmds_since(t0) if c[1] > 0.0]
        runs, n = [], 1
        for (_, v, w), (_, v0, w0) in zip(drive[1:], drive):
            if (v, w) == (v0, w0):
                n += 1
            else:
                runs.append(n)
                n = 1
        runs = sorted(runs[1:])     # the first run began before the window
        self.assertGreaterEqual(len(runs), 4, runs)
        self.assertGreaterEqual(runs[0], 2, runs)
        self.assertIn(runs[len(runs) // 2], (4, 5), runs)
        self.assertGreater(len(drive), 30)                  # ~40 in 2 s at 20 Hz

        # Collision -> back up (reverse at 0.5 m/s) -> turn in place -> drive again.
        with p.lock:
            p.collision = True
        st = p.wait_state(S.STATE_BACKING_UP, 3.0)
        with p.lock:
            p.collision = False
        self.assertGreaterEqual(st.collisions, 1)
        time.sleep(0.3)
        self.assertEqual(p.cmd, (-0.5, 0.0))
        p.wait_state(S.STATE_TURNING, 5.0)          # 0.6 m at 0.5 m/s = 1.2 s
        time.sleep(0.2)
        self.assertEqual(p.cmd[0], 0.0)
        self.assertEqual(abs(p.cmd[1]), 1.0)
        st = p.wait_state(S.STATE_DRIVING, 6.0)     # at most 135 deg at 1 rad/s = 2.4 s
        self.assertEqual(st.resets, 1)

        # A stale event source stops the robot (max_input_age_s 1 s) and it stays stopped.
        with p.lock:
            p.feeds.discard("bumpiness")
        p.wait_state(S.STATE_STALE, 3.0)
        time.sleep(0.2)
        t0 = time.monotonic()
        time.sleep(1.0)
        stopped = p.cmds_since(t0)
        self.assertGreater(len(stopped), 5)
        self.assertTrue(all(v == 0.0 and w == 0.0 for _, v, w in stopped), stopped)
        with p.lock:
            p.feeds.add("bumpiness")
        p.wait_state(S.STATE_DRIVING, 3.0)

        # Upside down (IMU gravity along -z) for flip_hold_s: flipped, sim/reset(random) called, driving.
        with p.lock:
            p.flipped = True
        p.wait_state(S.STATE_FLIPPED, 4.0)
        st = p.wait_state(S.STATE_DRIVING, 10.0)
        self.assertEqual(st.flips, 1)
        with p.lock:
            self.assertEqual(len(p.resets), 1)
            self.assertTrue(p.resets[0].random)
        self.assertGreater(st.distance_m, 1.0)
        self.assertGreater(st.time_collected_s, 2.0)

    def test_2_duration_exits_and_bad_config_refused(self):
        # A second collector in its own namespace, fed by a second plant, with a 3 s duration: it reaches
        # DONE and exits on its own (collect.launch marks it required, so the whole launch ends).
        plant = Plant(prefix="/short/")
        env = dict(os.environ)
        proc = subprocess.Popen(["rosrun", "badgr_learning", "collector", "__ns:=/short", "__name:=collector",
                                 "_duration_s:=3.0", "_shutdown_grace_s:=0.5", "_seed:=1"], env=env)
        try:
            rc = proc.wait(timeout=40.0)
        finally:
            if proc.poll() is None:
                proc.kill()
        self.assertEqual(rc, 0)
        st = plant.last_status()
        self.assertIsNotNone(st)
        self.assertEqual(st.state, S.STATE_DONE)
        # A typo in a parameter name is a clear error, not a silent default.
        out = subprocess.run(["rosrun", "badgr_learning", "collector", "__ns:=/bad", "_backup_speed:=0.3"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=30, env=env)
        self.assertEqual(out.returncode, 2, out.stdout)
        self.assertIn("unknown parameter", out.stdout)
        # 10 Hz cannot hold a command exactly 0.25 s (ticks at 0.0, 0.3, 0.5, ...): refused.
        out = subprocess.run(["rosrun", "badgr_learning", "collector", "__ns:=/bad_rate", "_rate_hz:=10.0"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=30, env=env)
        self.assertEqual(out.returncode, 2, out.stdout)
        self.assertIn("multiple of 1/dt_s", out.stdout)


if __name__ == "__main__":
    rostest.rosrun("badgr_learning", "collect_node", TestCollectorNode)
