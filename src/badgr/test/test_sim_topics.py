#!/usr/bin/env python3
"""rostest: sim.launch (wall world) publishes every topic at its rate (in sim time) with its frame, the static
TF, and serves sim/pause, sim/step and sim/reset; cmd_vel drives the robot into the wall."""
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Heading, SimGroundTruth
from badgr_msgs.srv import ResetRobot, StepSim
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, NavSatFix
from std_srvs.srv import SetBool
from tf2_msgs.msg import TFMessage

# topic: (type, expected rate in Hz of sim time, header frame) at the launch defaults
TOPICS = {
    "camera/image_raw": (Image, 10.0, "camera_optical_frame"),
    "camera/camera_info": (CameraInfo, 10.0, "camera_optical_frame"),
    "scan": (LaserScan, 10.0, "laser"),
    "imu/data": (Imu, 100.0, "imu_link"),
    "odometry/filtered": (Odometry, 50.0, "odom"),
    "navsat/fix": (NavSatFix, 5.0, "base_link"),
    "compass/heading": (Heading, 10.0, "base_link"),
    "sim/ground_truth/state": (SimGroundTruth, 50.0, "world"),
    "tf": (TFMessage, 50.0, "odom"),
}


# the sim's catch-up limit: behind its rtf cap by less than this it runs flat out to catch up (sim_node)
CATCH_UP_S = 0.5


def wall_wait(cond, timeout):
    """Wait on a condition with a wall-clock limit (never a fixed sleep)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.02)
    return cond()


class TestSimTopics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_topics_test")
        cls.msgs = {t: [] for t in TOPICS}
        cls.lock = threading.Lock()
        cls.subs = [rospy.Subscriber(t, typ, cls._cb, callback_args=t, queue_size=200)
                    for t, (typ, _, _) in TOPICS.items()]
        cls.static = []
        cls.clock = []
        rospy.Subscriber("tf_static", TFMessage, cls.static.append)
        rospy.Subscriber("/clock", Clock, lambda m: cls.clock.append(m.clock.to_sec()))
        cls.gt = []
        rospy.Subscriber("sim/ground_truth/state", SimGroundTruth, cls.gt.append)

    @classmethod
    def _cb(cls, msg, topic):
        with cls.lock:
            stamp = msg.transforms[0].header.stamp if topic == "tf" else msg.header.stamp
            frame = msg.transforms[0].header.frame_id if topic == "tf" else msg.header.frame_id
            cls.msgs[topic].append((stamp.to_sec(), frame, msg))

    def test_1_rates_and_frames(self):
        # collect at least 3 s of sim time of every topic
        self.assertTrue(wall_wait(lambda: all(len(v) > 0 for v in self.msgs.values()), 60.0),
                        "topics never seen: %s" % [t for t, v in self.msgs.items() if not v])
        t0 = max(v[0][0] for v in self.msgs.values())
        self.assertTrue(wall_wait(lambda: all(v[-1][0] > t0 + 3.0 for v in self.msgs.values()), 60.0))
        with self.lock:
            for topic, (_, rate, frame) in TOPICS.items():
                stamps = [s for s, _, _ in self.msgs[topic] if t0 <= s <= t0 + 3.0]
                # n stamps spanning (n - 1) periods over 3 s of sim time; allow one sample of slack
                measured = (len(stamps) - 1) / (stamps[-1] - stamps[0])
                self.assertAlmostEqual(measured, rate, delta=max(0.06 * rate, 0.5), msg=topic)
                self.assertEqual({f for _, f, _ in self.msgs[topic]}, {frame}, topic)
            img = self.msgs["camera/image_raw"][-1][2]
            self.assertEqual((img.encoding, img.width, img.height, len(img.data)),
                             ("rgb8", 160, 120, 160 * 120 * 3))
            scan = self.msgs["scan"][-1][2]
            self.assertEqual(len(scan.ranges), 360)
            self.assertEqual(scan.range_max, 12.0)
            odom = self.msgs["odometry/filtered"][-1][2]
            self.assertEqual(odom.child_frame_id, "base_link")
            imu = self.msgs["imu/data"][-1][2]
            self.assertAlmostEqual(imu.linear_acceleration.z, 9.81, delta=0.5)   # at rest: +g on z
            fix = self.msgs["navsat/fix"][-1][2]
            self.assertAlmostEqual(fix.latitude, 37.915021, delta=1e-3)        # within ~100 m of the origin
            self.assertAlmostEqual(fix.longitude, -122.334439, delta=1e-3)

    def measured_rtf(self, window_s):
        """Sim time over wall time across >= window_s of wall time, and the wall time it took."""
        w0, s0 = time.monotonic(), self.clock[-1]
        self.assertTrue(wall_wait(lambda: time.monotonic() - w0 > window_s and self.clock[-1] > s0, 30.0))
        w = time.monotonic() - w0
        return (self.clock[-1] - s0) / w, w

    @staticmethod
    def cap_bound(rtf, window_s):
        """The most a capped sim may advance per wall second over a window: it paces sim time to rtf x wall
        time since its origin and catches up a lag of up to CATCH_UP_S in a burst (sim_node), so over W s
        it can run rtf x (W + CATCH_UP_S); 5 % for the /clock delivery delay at both ends."""
        return rtf * (window_s + CATCH_UP_S) / window_s * 1.05

    def test_1b_rtf_cap(self):
        # the launch caps the real-time factor at 5 (uncapped, the sim runs at 15x or more). A lower
        # bound would only measure the machine's load (a starved simulator runs slower, by design); that the
        # clock advances is the wall_wait condition.
        self.assertTrue(wall_wait(lambda: self.clock, 30.0))
        rtf, w = self.measured_rtf(3.0)
        self.assertLess(rtf, self.cap_bound(5.0, w))

    def test_1c_rtf_is_live(self):
        # ~rtf is reread every second of wall time: lowered to 1.5, sim time keeps within the 1.5x cap's bound
        # once the change is in (the next poll, <= 1 s); then back to 5 for the other tests
        rospy.set_param("/sim/rtf", 1.5)
        try:
            t_set = time.monotonic()
            self.assertTrue(wall_wait(lambda: time.monotonic() - t_set > 1.5, 5.0))
            rtf, w = self.measured_rtf(3.0)
            self.assertLess(rtf, self.cap_bound(1.5, w))     # 1.88 at most: well below the old cap of 5
        finally:
            rospy.set_param("/sim/rtf", 5.0)

    def test_2_static_tf(self):
        self.assertTrue(wall_wait(lambda: self.static, 30.0))
        pairs = {(t.header.frame_id, t.child_frame_id) for m in self.static for t in m.transforms}
        self.assertEqual(pairs, {("base_link", "imu_link"), ("base_link", "laser"),
                                 ("base_link", "camera_link"), ("camera_link", "camera_optical_frame")})

    def test_3_pause_step_reset_and_drive(self):
        rospy.wait_for_service("sim/pause", 30.0)
        pause = rospy.ServiceProxy("sim/pause", SetBool)
        step = rospy.ServiceProxy("sim/step", StepSim)
        reset = rospy.ServiceProxy("sim/reset", ResetRobot)
        self.assertTrue(pause(True).success)
        t_paused = step(0).sim_time_s
        n_clock = len(self.clock)
        self.assertTrue(wall_wait(lambda: False, 0.3) is False)       # 0.3 s wall with the sim paused
        self.assertLessEqual(len(self.clock) - n_clock, 1)
        # 10 control periods of 0.01 s
        self.assertAlmostEqual(step(10).sim_time_s - t_paused, 0.10, delta=1e-6)
        self.assertTrue(pause(False).success)
        # a pose inside the wall is refused; a free one and a random one are accepted
        self.assertFalse(reset(False, 3.1, 0.0, 0.0).success)
        r = reset(False, 0.0, 0.0, 0.0)
        self.assertTrue(r.success, r.message)
        self.assertTrue(reset(True, 0.0, 0.0, 0.0).success)
        self.assertTrue(reset(False, 0.0, 0.0, 0.0).success)
        # drive into the wall (near face at x = 3.0 m): contact reported by the ground truth
        pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        cmd = Twist()
        cmd.linear.x = 1.0

        def contact():
            pub.publish(cmd)
            return any(g.in_contact and g.contact_geom == "wall" for g in self.gt[-20:])
        self.assertTrue(wall_wait(contact, 30.0),
                        "no wall contact; last x %.2f" % self.gt[-1].pose.position.x)
        self.assertLess(self.gt[-1].pose.position.x, 2.8)
        self.assertFalse(self.gt[-1].flipped)


if __name__ == "__main__":
    rostest.rosrun("badgr_sim", "sim_topics", TestSimTopics)
