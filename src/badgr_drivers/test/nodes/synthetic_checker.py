#!/usr/bin/env python3
"""Feeds the three detectors synthetic messages and checks what they publish (wall clock, no bag).

Topics (relative, remapped by test/synthetic.launch.xml): publishes scan, imu/data, odometry/filtered,
cmd_vel; listens to lidar/events/collision, imu/events/collision, events/bumpiness and /rosout.
"""
import math
import threading
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from badgr_msgs.msg import Bumpiness, Collision
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu, LaserScan

G = 9.81


def wait_for(cond, timeout_s, what):
    """Poll cond() until true or fail after timeout_s (a condition with a time limit, not a fixed sleep)."""
    deadline = rospy.get_time() + timeout_s
    while not rospy.is_shutdown() and rospy.get_time() < deadline:
        if cond():
            return
        rospy.sleep(0.01)
    raise AssertionError('timed out after %.1f s waiting for %s'
                         % (timeout_s, what() if callable(what) else what))


def make_scan(stamp, ranges):
    s = LaserScan()
    s.header.stamp = stamp
    s.header.frame_id = 'laser'
    s.angle_min = -math.pi
    s.angle_increment = 2.0 * math.pi / 360.0
    s.angle_max = s.angle_min + 359 * s.angle_increment
    s.range_min = 0.05
    s.range_max = 12.0
    s.ranges = ranges
    return s


class Feeder(threading.Thread):
    """IMU at 100 Hz, cmd_vel and odometry at 10 Hz, with a settable 'mode'."""

    def __init__(self):
        super().__init__(daemon=True)
        self.lock = threading.Lock()
        self.accel = (0.0, 0.0, G)
        self.gyro = (0.0, 0.0, 0.0)
        self.cmd = 0.0
        self.odom = 0.0
        self.stamp_offset = 0.0  # seconds added to now() for IMU stamps (clock jump tests)
        self.paused = False
        self.sent = []  # stamps of the IMU messages published [s]
        self.imu_pub = rospy.Publisher('imu/data', Imu, queue_size=50)
        self.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        self.odom_pub = rospy.Publisher('odometry/filtered', Odometry, queue_size=10)

    def set(self, **kw):
        with self.lock:
            for k, v in kw.items():
                setattr(self, k, v)

    def publish_imu(self, stamp, accel, gyro):
        m = Imu()
        m.header.stamp = stamp
        m.header.frame_id = 'imu_link'
        m.orientation_covariance[0] = -1.0
        m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = accel
        m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = gyro
        self.imu_pub.publish(m)
        with self.lock:
            self.sent.append(stamp.to_sec())

    def run(self):
        rate = rospy.Rate(100)
        k = 0
        while not rospy.is_shutdown():
            with self.lock:
                paused, accel, gyro = self.paused, self.accel, self.gyro
                cmd, odom, off = self.cmd, self.odom, self.stamp_offset
            if not paused:
                now = rospy.Time.now()
                sign = 1.0 if k % 2 == 0 else -1.0
                self.publish_imu(now + rospy.Duration(off), accel, tuple(sign * g for g in gyro))
                if k % 10 == 0:
                    t = Twist()
                    t.linear.x = cmd
                    self.cmd_pub.publish(t)
                    o = Odometry()
                    o.header.stamp = now
                    o.header.frame_id = 'odom'
                    o.child_frame_id = 'base_link'
                    o.twist.twist.linear.x = odom
                    self.odom_pub.publish(o)
            k += 1
            rate.sleep()


class SyntheticTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('synthetic_checker')
        cls.lock = threading.Lock()
        cls.lidar = []
        cls.imu = []
        cls.bump = []
        cls.logs = []
        rospy.Subscriber('lidar/events/collision', Collision, lambda m: cls._add(cls.lidar, m),
                         queue_size=100)
        rospy.Subscriber('imu/events/collision', Collision, lambda m: cls._add(cls.imu, m), queue_size=100)
        rospy.Subscriber('events/bumpiness', Bumpiness, lambda m: cls._add(cls.bump, m), queue_size=100)
        rospy.Subscriber('/rosout', Log, lambda m: cls._add(cls.logs, m), queue_size=1000)
        cls.scan_pub = rospy.Publisher('scan', LaserScan, queue_size=100)
        cls.feeder = Feeder()
        # Nodelets in one manager share one connection per topic: one subscriber each is enough here;
        # that both IMU consumers listen is proven by their first outputs below.
        pubs = [cls.scan_pub, cls.feeder.imu_pub, cls.feeder.cmd_pub, cls.feeder.odom_pub]
        need = [1, 1, 1, 1]
        wait_for(lambda: all(p.get_num_connections() >= n for p, n in zip(pubs, need)), 30.0,
                 lambda: 'detectors to subscribe (connections %s, need %s)'
                 % ([p.get_num_connections() for p in pubs], need))
        cls.feeder.start()
        wait_for(lambda: cls.imu and cls.bump, 10.0, 'first IMU collision and bumpiness messages')

    @classmethod
    def _add(cls, lst, m):
        with cls.lock:
            lst.append(m)

    def latest(self, lst):
        with self.lock:
            return lst[-1] if lst else None

    def count_logs(self, text):
        with self.lock:
            return sum(1 for m in self.logs if text in m.msg)

    def scan_result(self, ranges, expect_output=True):
        """Publish one scan and return the Collision with its stamp (waits until it arrives)."""
        stamp = rospy.Time.now()
        self.scan_pub.publish(make_scan(stamp, ranges))
        if not expect_output:
            return stamp

        def found():
            with self.lock:
                return any(m.header.stamp == stamp for m in self.lidar)
        wait_for(found, 5.0, 'Collision for the scan stamped %s' % stamp)
        with self.lock:
            return [m for m in self.lidar if m.header.stamp == stamp][0]

    def test_1_lidar_open_and_wall(self):
        inf = float('inf')
        r = self.scan_result([inf] * 360)
        self.assertFalse(r.collision)
        self.assertEqual(r.source, Collision.SOURCE_LIDAR)
        self.assertEqual(r.header.frame_id, 'laser')
        self.assertTrue(math.isnan(r.nearest_range_m))
        # A wall 0.30 m ahead of the laser over +-10 beams (beam 180 looks along +x); the laser sits 0.12 m
        # ahead of base_link (default), so the wall is at x = 0.42: clearance 0.42 - 0.254 = 0.166 < 0.2 m.
        ranges = [inf] * 360
        for i in range(170, 191):
            ranges[i] = 0.3 / math.cos(math.radians(i - 180))
        r = self.scan_result(ranges)
        self.assertTrue(r.collision)
        self.assertEqual(r.kind, Collision.KIND_CLOSE)
        self.assertAlmostEqual(r.footprint_clearance_m, 0.166, places=4)
        self.assertLess(abs(r.nearest_bearing_rad), math.radians(10.5))
        # One noisy beam at 0.3 m does not trip (min_cluster_beams 3).
        ranges = [inf] * 360
        ranges[90] = 0.3
        self.assertFalse(self.scan_result(ranges).collision)

    def test_2_lidar_bad_input(self):
        inf, nan = float('inf'), float('nan')
        ranges = [inf] * 360
        for i in range(0, 360, 7):
            ranges[i] = nan
        ranges[100:103] = [-inf] * 3
        for _ in range(20):
            r = self.scan_result(ranges)
            self.assertFalse(r.collision)  # usable: NaN / -inf beams ignored, nothing else near
        # An empty scan and an all-NaN scan publish nothing (safe stop: the stream goes stale) ...
        empty_stamp = self.scan_result([], expect_output=False)
        nan_stamp = self.scan_result([nan] * 360, expect_output=False)
        # ... and the detector carries on: the next good scan is answered (same connection, in order).
        ranges = [inf] * 360
        ranges[5:8] = [0.0] * 3  # zero ranges: a further cause, logged after the others
        self.assertFalse(self.scan_result(ranges).collision)
        with self.lock:
            stamps = [m.header.stamp for m in self.lidar]
        self.assertNotIn(empty_stamp, stamps)
        self.assertNotIn(nan_stamp, stamps)
        wait_for(lambda: self.count_logs('[/lidar_collision] zero/negative ranges') >= 1, 10.0,
                 lambda: 'zero-range warning; have %s' % [m.msg for m in self.logs][-10:])
        # 21 scans with NaN beams, one warning.
        self.assertEqual(self.count_logs('[/lidar_collision] NaN ranges'), 1)
        self.assertEqual(self.count_logs('[/lidar_collision] -inf ranges'), 1)
        self.assertEqual(self.count_logs('[/lidar_collision] scan with no ranges'), 1)
        self.assertEqual(self.count_logs('[/lidar_collision] scan without a single valid beam'), 1)

    def test_3_imu_stall_and_rate(self):
        self.feeder.set(accel=(0.0, 0.0, G), gyro=(0.02, 0.0, 0.0), cmd=1.0, odom=1.0)
        wait_for(lambda: self.latest(self.imu) is not None and
                 self.latest(self.imu).commanded_speed_mps > 0.9,
                 5.0, 'IMU detector to see the command')
        self.assertFalse(self.latest(self.imu).collision)
        # Publish rate, on the IMU stamps (not the wall clock: a starved feeder sends fewer samples): both
        # IMU-fed detectors publish once per 20 Hz cell of the stamp grid that holds a sample, never twice.
        t0 = rospy.get_time()
        wait_for(lambda: rospy.get_time() - t0 >= 2.0, 5.0, '2 s to pass')
        t1 = rospy.get_time() - 0.2
        wait_for(lambda: all(self.latest(x).header.stamp.to_sec() > t1 for x in (self.imu, self.bump)), 5.0,
                 'IMU collision and bumpiness messages past the window')
        # whole cells only: the message of the cell holding t0 may carry a sample stamped before t0
        c0, c1 = math.floor(t0 / 0.05) + 1, math.floor(t1 / 0.05) - 1
        with self.feeder.lock:
            cells_in = {math.floor(t / 0.05) for t in self.feeder.sent} & set(range(c0, c1 + 1))
        self.assertGreater(len(cells_in), 10, 'the feeder sent too few IMU samples')
        for name, lst in (('imu collision', self.imu), ('bumpiness', self.bump)):
            with self.lock:
                cells_out = [c for c in (math.floor(m.header.stamp.to_sec() / 0.05) for m in lst)
                             if c0 <= c <= c1]
            self.assertEqual(len(cells_out), len(set(cells_out)), '%s: two messages in one 50 ms cell' % name)
            self.assertEqual(set(cells_out), cells_in, '%s: cells with a sample and no message' % name)
        # Wheels stalled: odometry 0.05 m/s for a 1 m/s command (< 0.3 x) -> STUCK after 0.7 s.
        self.feeder.set(odom=0.05)
        wait_for(lambda: self.latest(self.imu).collision, 5.0, 'stall to be reported')
        m = self.latest(self.imu)
        self.assertEqual(m.kind, Collision.KIND_STUCK)
        self.assertEqual(m.source, Collision.SOURCE_IMU)
        self.assertEqual(m.header.frame_id, 'imu_link')
        self.assertAlmostEqual(m.body_speed_mps, 0.05, places=5)
        self.feeder.set(odom=1.0)
        wait_for(lambda: not self.latest(self.imu).collision, 5.0, 'stall to clear')

    def test_4_imu_flip(self):
        self.feeder.set(accel=(0.0, G, 0.0), gyro=(0.0, 0.0, 0.0), cmd=0.0, odom=0.0)  # on its side
        wait_for(lambda: self.latest(self.imu).kind == Collision.KIND_FLIP, 5.0, 'flip')
        self.assertTrue(self.latest(self.imu).collision)
        self.assertGreater(self.latest(self.imu).tilt_rad, math.radians(60))
        self.feeder.set(accel=(0.0, 0.0, G))
        wait_for(lambda: not self.latest(self.imu).collision, 5.0, 'flip to clear')

    def test_5_bumpiness(self):
        self.feeder.set(accel=(0.0, 0.0, G), gyro=(0.3, 0.4, 0.0), cmd=1.0, odom=1.0)  # |(wx, wy)| = 0.5
        wait_for(lambda: self.latest(self.bump) is not None and self.latest(self.bump).bumpy and
                 abs(self.latest(self.bump).angular_speed_radps - 0.5) < 1e-4, 5.0, 'bumpy, 0.5 rad/s')
        b = self.latest(self.bump)
        self.assertAlmostEqual(b.angular_speed_radps, 0.5, places=4)
        # The launch file's 0.15 survives the dynamic_reconfigure server's start (same parameter name).
        self.assertAlmostEqual(b.threshold_radps, 0.15, places=6)
        self.assertEqual(b.header.frame_id, 'imu_link')
        self.assertGreaterEqual(b.samples, 5)
        self.feeder.set(gyro=(0.0, 0.0, 1.0))  # turning in place: yaw rate only, not bumpy
        wait_for(lambda: not self.latest(self.bump).bumpy and
                 self.latest(self.bump).angular_speed_radps < 1e-6,
                 5.0, 'not bumpy')

    def test_6_bad_imu_stamps(self):
        self.feeder.set(accel=(0.0, 0.0, G), gyro=(0.0, 0.0, 0.0), cmd=0.0, odom=0.0, paused=True)
        now = rospy.Time.now()
        # Non-monotonic: 30 samples 0.3 s older than the newest; NaN values; then a clock jump back 10 s.
        self.feeder.publish_imu(now, (0, 0, G), (0, 0, 0))
        for _ in range(30):
            self.feeder.publish_imu(now - rospy.Duration(0.3), (0, 0, G), (0, 0, 0))
        for _ in range(30):
            self.feeder.publish_imu(now, (float('nan'), 0, G), (float('nan'), 0, 0))
        self.feeder.set(stamp_offset=-10.0, paused=False)
        back = now - rospy.Duration(9.0)
        wait_for(lambda: self.latest(self.imu).header.stamp < back and
                 self.latest(self.bump).header.stamp < back,
                 5.0, 'both detectors to follow the jumped clock')
        for node in ('imu_collision', 'bumpiness'):
            wait_for(lambda: self.count_logs('[/%s] IMU stamps jumped back' % node) >= 1, 10.0,
                     'jump warning')
            self.assertEqual(self.count_logs('[/%s] IMU stamps not monotonic' % node), 1)
            self.assertEqual(self.count_logs('[/%s] IMU sample with NaN/inf' % node), 1)
            self.assertEqual(self.count_logs('[/%s] IMU stamps jumped back' % node), 1)
        # Jump forward again: accepted as is, and the detectors keep publishing fresh stamps.
        self.feeder.set(stamp_offset=0.0)
        wait_for(lambda: self.latest(self.imu).header.stamp > now and
                 self.latest(self.bump).header.stamp > now,
                 5.0, 'fresh stamps after the jump forward')

    def test_7_dynamic_reconfigure(self):
        inf = float('inf')
        # A wall 0.45 m ahead of the laser: x = 0.57 m, clearance 0.316 m: clear at trip 0.2 m ...
        ranges = [inf] * 360
        for i in range(175, 186):
            ranges[i] = 0.45 / math.cos(math.radians(i - 180))
        self.assertFalse(self.scan_result(ranges).collision)
        lidar = dynamic_reconfigure.client.Client('/lidar_collision', timeout=10)
        lidar.update_configuration({'trip_distance_m': 0.5})
        # ... a collision at trip 0.5 m
        self.assertTrue(self.scan_result(ranges).collision)
        lidar.update_configuration({'trip_distance_m': 0.2})
        self.assertFalse(self.scan_result(ranges).collision)
        # Bumpiness threshold raised above the 0.5 rad/s being fed: not bumpy, and the message says 1.0.
        self.feeder.set(accel=(0.0, 0.0, G), gyro=(0.3, 0.4, 0.0), cmd=0.0, odom=0.0, paused=False,
                        stamp_offset=0.0)
        bump = dynamic_reconfigure.client.Client('/bumpiness', timeout=10)
        bump.update_configuration({'threshold_radps': 1.0})
        wait_for(lambda: abs(self.latest(self.bump).threshold_radps - 1.0) < 1e-6 and
                 not self.latest(self.bump).bumpy, 5.0, 'threshold 1.0 in force')
        bump.update_configuration({'threshold_radps': 0.15})
        wait_for(lambda: self.latest(self.bump).bumpy, 5.0, 'bumpy again at 0.15')

    def test_8_imu_quiet_rule_live(self):
        # Commanded and turning (|w| 0.5 rad/s, odometry at the command: no stall), then the gyro falls to
        # 0.02 rad/s with odometry still at the command (wheels spinning against an obstacle): stuck by the
        # quiet rule (defaults: mean |w| < 0.06 over 1 s after a window above 0.15).
        self.feeder.set(accel=(0.0, 0.0, G), gyro=(0.0, 0.0, 0.5), cmd=1.0, odom=1.0, paused=False,
                        stamp_offset=0.0)
        wait_for(lambda: self.latest(self.imu).commanded_speed_mps > 0.9 and
                 self.latest(self.imu).angular_speed_radps > 0.4, 5.0, 'commanded and turning')
        t0 = rospy.get_time()
        wait_for(lambda: rospy.get_time() - t0 >= 2.2, 5.0, 'two windows commanded')
        self.assertFalse(self.latest(self.imu).collision)
        self.feeder.set(gyro=(0.02, 0.0, 0.0))
        wait_for(lambda: self.latest(self.imu).collision, 5.0, 'quiet rule to report stuck')
        m = self.latest(self.imu)
        self.assertEqual(m.kind, Collision.KIND_STUCK)
        self.assertAlmostEqual(m.body_speed_mps, 1.0, places=5)   # odometry says moving: not the stall rule
        self.assertLess(m.angular_speed_radps, 0.06)
        imu = dynamic_reconfigure.client.Client('/imu_collision', timeout=10)
        # A drop threshold below the quiet one is rejected, and the live values go back to those in force.
        kept = imu.update_configuration({'moving_gyro_radps': 0.03})
        self.assertAlmostEqual(kept['moving_gyro_radps'], 0.15, places=6)
        wait_for(lambda: self.count_logs('[/imu_collision] reconfigure rejected') >= 1, 10.0,
                 'the rejection to be logged')
        # The rule switched off live: the report clears while the gyro stays quiet.
        imu.update_configuration({'quiet_gyro_radps': 0.0})
        wait_for(lambda: not self.latest(self.imu).collision, 5.0, 'quiet rule off: stuck to clear')
        imu.update_configuration({'quiet_gyro_radps': 0.06})
        self.feeder.set(cmd=0.0, odom=0.0, gyro=(0.0, 0.0, 0.0))


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'synthetic_checker', SyntheticTest)
