#!/usr/bin/env python3
"""Sim time (/use_sim_time) with a /clock that jumps back 10 s (a simulator reset): the detectors keep
running, follow the new time line and warn once (see clock_jump.test). The checker drives /clock."""
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Bumpiness, Collision
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import Imu, LaserScan


class ClockJumpTest(unittest.TestCase):
    def test_clock_jump(self):
        rospy.init_node('clock_jump_checker')
        lock = threading.Lock()
        got = {'imu': [], 'lidar': [], 'bump': [], 'log': []}

        def add(key):
            def f(m):
                with lock:
                    got[key].append(m)
            return f
        rospy.Subscriber('events/collision', Collision,
                         lambda m: add('lidar' if m.source == Collision.SOURCE_LIDAR else 'imu')(m),
                         queue_size=1000)
        rospy.Subscriber('events/bumpiness', Bumpiness, add('bump'), queue_size=1000)
        rospy.Subscriber('/rosout', Log, add('log'), queue_size=1000)
        clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
        imu_pub = rospy.Publisher('imu/data', Imu, queue_size=100)
        scan_pub = rospy.Publisher('scan', LaserScan, queue_size=10)
        cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        deadline = time.monotonic() + 30
        while min(p.get_num_connections() for p in (imu_pub, scan_pub, cmd_pub)) == 0:
            self.assertLess(time.monotonic(), deadline, 'detectors did not subscribe')
            time.sleep(0.05)

        def run(t0, seconds):
            """Drive sim time from t0 for seconds (10 ms steps, ~wall speed): clock, IMU, 10 Hz scan/cmd."""
            for k in range(int(seconds * 100)):
                t = rospy.Time.from_sec(t0 + 0.01 * k)
                clock_pub.publish(Clock(clock=t))
                imu = Imu()
                imu.header.stamp = t
                imu.header.frame_id = 'imu_link'
                imu.linear_acceleration.z = 9.81
                imu_pub.publish(imu)
                if k % 10 == 0:
                    s = LaserScan()
                    s.header.stamp = t
                    s.header.frame_id = 'laser'
                    s.angle_min, s.angle_increment = -3.14159, 2 * 3.14159 / 360
                    s.range_min, s.range_max = 0.1, 12.0
                    s.ranges = [float('inf')] * 360
                    scan_pub.publish(s)
                    cmd_pub.publish(Twist())
                time.sleep(0.01)
        run(100.0, 3.0)
        with lock:
            self.assertTrue(got['imu'] and got['lidar'] and got['bump'], 'no events before the jump')
            n_before = {k: len(v) for k, v in got.items()}
        run(90.0, 3.0)  # the simulator was reset: sim time restarts 10 s earlier
        deadline = time.monotonic() + 10
        while True:
            with lock:
                after = {k: [m for m in got[k][n_before[k]:] if m.header.stamp.to_sec() < 95.0]
                         for k in ('imu', 'lidar', 'bump')}
                jumps = [m for m in got['log'] if 'IMU stamps jumped back' in m.msg]
            if all(len(v) > 10 for v in after.values()) and len(jumps) >= 2:
                break
            self.assertLess(time.monotonic(), deadline, 'detectors did not follow the jumped clock: %s, %d '
                            'warnings' % ({k: len(v) for k, v in after.items()}, len(jumps)))
            time.sleep(0.05)
        # once per detector that keeps IMU state (collision, bumpiness), not once per message
        self.assertEqual(len([m for m in jumps if '[/imu_collision_detector]' in m.msg]), 1)
        self.assertEqual(len([m for m in jumps if '[/bumpiness_labeller]' in m.msg]), 1)


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'clock_jump_checker', ClockJumpTest)
