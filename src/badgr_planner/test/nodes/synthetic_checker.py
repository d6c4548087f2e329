#!/usr/bin/env python3
"""rostest checker of the planner (node or nodelet, policy lidar) against synthetic inputs.

It plays a robot at the sim's GPS origin heading east (ENU yaw 0) and checks: it drives towards the goal
(turns left for a goal to the north), turns away from a wall in the scan, validates planner/set_goal,
stops on stale inputs, stops at the goal, and publishes candidate markers; the goal term's form changes
live through dynamic_reconfigure, and a bad form is refused with the one in use kept.
"""
import math
import sys
import threading
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from badgr_msgs.msg import Heading, Plan
from badgr_msgs.srv import SetGoal
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan, NavSatFix, NavSatStatus
from visualization_msgs.msg import MarkerArray

LAT0, LON0 = 37.915021, -122.334439
M_PER_DEG_LAT = 111000.0 * 0.99948   # ~110.94 km at 37.9 deg (WGS84 meridian arc; the tests need < 1 %)
M_PER_DEG_LON = 111320.0 * math.cos(math.radians(LAT0))


def offset(north_m, east_m):
    return LAT0 + north_m / M_PER_DEG_LAT, LON0 + east_m / M_PER_DEG_LON


class Robot:
    """Publishes odometry, fix, heading and a scan at 20 Hz; a flag per input pauses it."""

    def __init__(self):
        self.pub = {'odom': rospy.Publisher('odometry/filtered', Odometry, queue_size=1),
                    'fix': rospy.Publisher('navsat/fix', NavSatFix, queue_size=1),
                    'heading': rospy.Publisher('compass/heading', Heading, queue_size=1),
                    'scan': rospy.Publisher('scan', LaserScan, queue_size=1)}
        self.paused = set()
        self.wall_x = None  # a wall across the path this far ahead of the laser [m]
        self.lat, self.lon = LAT0, LON0
        self.lock = threading.Lock()
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def run(self):
        rate = rospy.Rate(20)
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            with self.lock:
                paused, wall, lat, lon = set(self.paused), self.wall_x, self.lat, self.lon
            if 'odom' not in paused:
                o = Odometry()
                o.header.stamp = now
                o.pose.pose.orientation.w = 1.0
                self.pub['odom'].publish(o)
            if 'fix' not in paused:
                f = NavSatFix()
                f.header.stamp = now
                f.status.status = NavSatStatus.STATUS_FIX
                f.latitude, f.longitude = lat, lon
                self.pub['fix'].publish(f)
            h = Heading()
            h.header.stamp = now
            h.heading_rad = 0.0
            self.pub['heading'].publish(h)
            s = LaserScan()
            s.header.stamp = now
            s.angle_min, s.angle_increment = -math.pi, 2 * math.pi / 360
            s.angle_max = s.angle_min + 359 * s.angle_increment
            s.range_min, s.range_max = 0.1, 12.0
            ranges = []
            for i in range(360):
                a = s.angle_min + i * s.angle_increment
                r = float('inf')
                if wall is not None and math.cos(a) > 1e-3:
                    d = wall / math.cos(a)
                    if abs(d * math.sin(a)) <= 3.0:
                        r = d
                ranges.append(r)
            s.ranges = ranges
            self.pub['scan'].publish(s)
            rate.sleep()


class PlannerSynthetic(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('planner_synthetic_checker')
        cls.cmds, cls.plans, cls.markers = [], [], []
        rospy.Subscriber('cmd_vel', Twist, lambda m: cls.cmds.append((rospy.Time.now(), m)))
        rospy.Subscriber('planner/plan', Plan, lambda m: cls.plans.append(m))
        rospy.Subscriber('planner/candidates', MarkerArray, lambda m: cls.markers.append(m))
        cls.robot = Robot()
        rospy.wait_for_service('planner/set_goal', timeout=30.0)
        cls.set_goal = rospy.ServiceProxy('planner/set_goal', SetGoal)

    def wait_for(self, cond, timeout, what):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if cond():
                return
            time.sleep(0.05)
        self.fail('timed out after %.0f s waiting for %s' % (timeout, what))

    def last_plans(self, n=3):
        return self.plans[-n:]

    def test_1_set_goal_validation(self):
        r = self.set_goal(95.0, 0.0)
        self.assertFalse(r.accepted)
        self.assertIn('latitude', r.reason)
        r = self.set_goal(float('nan'), 0.0)
        self.assertFalse(r.accepted)
        # 0.2 deg of latitude is ~22 km: farther than max_goal_distance_m (10 km), refused once the planner
        # has a fix (before the first fix the distance cannot be checked; the control loop checks it then).
        self.wait_for(lambda: not self.set_goal(LAT0 + 0.2, LON0).accepted, 20.0, 'the far goal refused')
        r = self.set_goal(LAT0 + 0.2, LON0)
        self.assertIn('max_goal_distance_m', r.reason)

    def test_2_turns_left_towards_a_goal_to_the_north(self):
        lat, lon = offset(20.0, 0.0)  # heading east, goal 20 m north: bearing +90 deg (left)
        r = self.set_goal(lat, lon)
        self.assertTrue(r.accepted, r.reason)
        n0 = len(self.plans)
        self.wait_for(lambda: len(self.plans) >= n0 + 4, 20.0, 'four plans')
        p = self.plans[-1]
        self.assertEqual(p.policy, 'lidar')
        self.assertAlmostEqual(p.goal_distance_m, 20.0, delta=0.3)
        self.assertAlmostEqual(p.goal_bearing_rad, math.pi / 2, delta=0.02)
        self.assertEqual(len(p.angular_radps), 8)
        self.assertEqual(p.num_samples, 4096)
        self.assertEqual(p.state, Plan.STATE_PLANNING)
        self.assertEqual(p.stop_reason, '')
        self.assertGreater(p.rate_hz, 0.0)  # over the last second; no value asserted (wall clock here)
        # Every step of the horizon turning left at up to 1 rad/s still leaves the goal ahead-left: the
        # planner must command a strong left turn.
        self.assertGreater(self.cmds[-1][1].angular.z, 0.5)
        self.assertAlmostEqual(self.cmds[-1][1].linear.x, 0.8, places=5)

    def test_3_turns_away_from_a_wall(self):
        lat, lon = offset(0.0, 30.0)  # goal 30 m straight ahead (east), behind a wall
        self.assertTrue(self.set_goal(lat, lon).accepted)
        with self.robot.lock:
            self.robot.wall_x = 1.2  # 1.2 m ahead of the laser = 1.32 m ahead of base_link
        n0 = len(self.plans)
        self.wait_for(lambda: len(self.plans) >= n0 + 8, 20.0, 'eight plans')
        p = self.plans[-1]
        # Straight on, the inflated footprint's front (x + 0.355 m) reaches the wall at step 4 (x = 1.0 m):
        # the plan must turn away. Rolling out the executed plan (unicycle, dt 0.25 s, midpoint heading),
        # no corner of the 0.71 x 0.63 m inflated footprint may reach x = 1.32 m.
        x = y = yaw = 0.0
        worst = -1.0
        for v, w in zip(p.linear_mps, p.angular_radps):
            x += v * 0.25 * math.cos(yaw + 0.125 * w)
            y += v * 0.25 * math.sin(yaw + 0.125 * w)
            yaw += 0.25 * w
            for u, s in ((0.355, 0.315), (0.355, -0.315), (-0.355, 0.315), (-0.355, -0.315)):
                worst = max(worst, x + u * math.cos(yaw) - s * math.sin(yaw))
        self.assertLess(worst, 1.32, 'the chosen plan drives into the wall: %r' % (list(p.angular_radps),))
        # It does so by turning: over the 2 s horizon the heading changes by more than 0.5 rad (sum w dt).
        self.assertGreater(abs(yaw), 0.5)
        self.assertEqual(max(p.collision_prob), 0.0)  # the best sample is collision-free
        self.wait_for(lambda: len(self.markers) > 0, 10.0, 'candidate markers')
        names = {m.ns for m in self.markers[-1].markers}
        self.assertEqual(names, {'candidates', 'plan', 'goal_direction'})
        with self.robot.lock:
            self.robot.wall_x = None

    def test_4_stops_on_stale_odometry(self):
        n0 = len(self.cmds)
        self.wait_for(lambda: len(self.cmds) > n0 and self.cmds[-1][1].linear.x > 0.5, 10.0, 'driving')
        with self.robot.lock:
            self.robot.paused.add('odom')
        t0 = rospy.Time.now()
        # max_age_odom_s 0.5 + one 0.25 s period: a zero command within ~0.75 s; allow 3 s.
        late = t0 + rospy.Duration(0.5)
        self.wait_for(lambda: self.cmds[-1][0] > late and self.cmds[-1][1].linear.x == 0.0,
                      3.0, 'a zero cmd_vel after odometry stopped')
        # A Plan is published while stopped too, with the state and the reason (no rosout parsing).
        self.wait_for(lambda: self.plans[-1].state == Plan.STATE_STOPPED, 3.0, 'a Plan with STATE_STOPPED')
        self.assertIn('odometry', self.plans[-1].stop_reason)
        self.assertEqual(len(self.plans[-1].angular_radps), 0)
        with self.robot.lock:
            self.robot.paused.discard('odom')
        self.wait_for(lambda: self.cmds[-1][1].linear.x > 0.5, 5.0, 'driving again once odometry is back')

    def test_5_stops_at_the_goal(self):
        lat, lon = offset(1.0, 1.0)  # 1.41 m away: inside the 2 m goal radius
        self.assertTrue(self.set_goal(lat, lon).accepted)
        self.wait_for(lambda: any(p.goal_reached for p in self.last_plans()), 10.0, 'goal_reached')
        # Every later Plan says so: GOAL_REACHED with goal_reached true.
        self.wait_for(lambda: len(self.plans) > 2 and all(
            p.state == Plan.STATE_GOAL_REACHED and p.goal_reached for p in self.plans[-2:]),
            5.0, 'GOAL_REACHED Plans')
        t0 = rospy.Time.now()
        self.wait_for(lambda: self.cmds[-1][0] > t0 and self.cmds[-1][1].linear.x == 0.0
                      and self.cmds[-1][1].angular.z == 0.0, 5.0, 'a zero cmd_vel at the goal')

    def test_6_goal_form_is_live(self):
        client = dynamic_reconfigure.client.Client('planner', timeout=30.0)
        c = client.get_configuration(timeout=10.0)
        # planner.yaml's defaults: the linear form, the sigmoid's centre 0.4 and scale 100 ready
        self.assertEqual((c['goal_angle_form'], c['goal_sigmoid_center'], c['goal_sigmoid_scale']),
                         ('linear', 0.4, 100.0))
        c = client.update_configuration({'goal_angle_form': 'sigmoid', 'goal_sigmoid_center': 0.6})
        self.assertEqual((c['goal_angle_form'], c['goal_sigmoid_center'], c['goal_sigmoid_scale']),
                         ('sigmoid', 0.6, 100.0))
        # A form that is neither is refused whole: the shape in use (read back from the critic) is reported.
        c = client.update_configuration({'goal_angle_form': 'step', 'goal_sigmoid_center': 0.3})
        self.assertEqual((c['goal_angle_form'], c['goal_sigmoid_center'], c['goal_sigmoid_scale']),
                         ('sigmoid', 0.6, 100.0))
        c = client.update_configuration({'goal_angle_form': 'linear', 'goal_sigmoid_center': 0.4})
        self.assertEqual((c['goal_angle_form'], c['goal_sigmoid_center']), ('linear', 0.4))
        # Still planning after the changes: a goal to the north is still turned to.
        lat, lon = offset(20.0, 0.0)
        self.assertTrue(self.set_goal(lat, lon).accepted)
        n0 = len(self.plans)
        self.wait_for(lambda: len(self.plans) >= n0 + 4, 20.0, 'four plans')
        self.assertEqual(self.plans[-1].state, Plan.STATE_PLANNING)


if __name__ == '__main__':
    rostest.rosrun('badgr_planner', 'planner_synthetic', PlannerSynthetic, sys.argv)
