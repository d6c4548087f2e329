#!/usr/bin/env python3
"""Drives the simulated Jackal through one scripted pattern (for recording the detectors' test bags).

Publishes cmd_vel at 10 Hz of sim time and exits when the pattern is done (record_test_bag.launch marks
it required, so the simulator and the recorder stop with it). Reads sim/ground_truth/state only to decide
when a push into an obstacle has lasted long enough: the recorded labels come from the detectors, the
ground truth is for their evaluation.

Patterns (~param pattern):
  wall      drive at a wall, keep pushing 1.5 s after contact, back up, turn, repeat (cycles)
  urban     time-correlated random steering within the robot profile's action limits (~linear_min_mps,
            ~linear_max_mps, ~angular_min_radps, ~angular_max_radps: sim.yaml, loaded by
            record_test_bag.launch); same push/back-up/turn reset on contact
  grass     concrete -> grass -> concrete runs at 1.0 and 1.25 m/s with 180 deg turns
  tall      through the tall-grass band and back (no contact expected)
  thick     drive into thick grass until stalled 1.5 s, back up, turn a little, repeat (cycles)
"""
import math
import random

import rospy
from badgr_msgs.msg import SimGroundTruth
from geometry_msgs.msg import Twist


class Driver:
    def __init__(self):
        self.pattern = rospy.get_param('~pattern')
        self.cycles = int(rospy.get_param('~cycles', 5))
        self.duration_s = float(rospy.get_param('~duration_s', 60.0))
        self.rng = random.Random(int(rospy.get_param('~seed', 0)))
        # Required (no defaults here): the robot profile's action limits [m/s, rad/s].
        self.linear_mps = (float(rospy.get_param('~linear_min_mps')),
                           float(rospy.get_param('~linear_max_mps')))
        self.angular_radps = (float(rospy.get_param('~angular_min_radps')),
                              float(rospy.get_param('~angular_max_radps')))
        self.pub = rospy.Publisher('cmd_vel', Twist, queue_size=1)
        self.gt = None
        rospy.Subscriber('sim/ground_truth/state', SimGroundTruth, self._on_gt, queue_size=10)

    def _on_gt(self, m):
        self.gt = m

    def send(self, v, w):
        t = Twist()
        t.linear.x, t.angular.z = v, w
        self.pub.publish(t)

    def hold(self, v, w, seconds, until=None):
        """Command (v, w) at 10 Hz for seconds, or until until() is true. Returns True if until() fired."""
        rate = rospy.Rate(10)
        end = rospy.get_time() + seconds
        while not rospy.is_shutdown() and rospy.get_time() < end:
            if until is not None and until():
                return True
            self.send(v, w)
            rate.sleep()
        return False

    def contact_for(self, seconds):
        """A predicate: true once the ground truth has reported contact (or a stall) for seconds."""
        state = {'since': None}

        def pred():
            g = self.gt
            stuck = g is not None and (g.in_contact or abs(g.twist.linear.x) < 0.05)
            now = rospy.get_time()
            if not stuck:
                state['since'] = None
                return False
            if state['since'] is None:
                state['since'] = now
            return now - state['since'] >= seconds
        return pred

    def reset_manoeuvre(self, turn_min=0.6, turn_max=1.5):
        self.hold(0.0, 0.0, 0.3)
        self.hold(-0.6, 0.0, 1.5)
        self.hold(0.0, 0.0, 0.3)
        self.hold(0.0, self.rng.choice((-1.0, 1.0)), self.rng.uniform(turn_min, turn_max))

    def run(self):
        while not rospy.is_shutdown() and (self.gt is None or self.pub.get_num_connections() == 0):
            rospy.sleep(0.05)
        self.hold(0.0, 0.0, 1.0)  # settle on the ground
        p = self.pattern
        if p == 'wall':
            for _ in range(self.cycles):
                # Settling 0.5 s first: the speed check of contact_for must not fire at standstill.
                self.hold(1.0, 0.0, 0.8)
                self.hold(1.0, 0.0, 10.0, until=self.contact_for(1.5))
                self.reset_manoeuvre()
        elif p == 'urban':
            end = rospy.get_time() + self.duration_s
            w = 0.0
            while not rospy.is_shutdown() and rospy.get_time() < end:
                v = self.rng.uniform(*self.linear_mps)
                w = 0.7 * w + 0.3 * self.rng.uniform(*self.angular_radps)
                self.hold(v, w, 0.5)
                if self.contact_for(0.0)() and self.gt.in_contact:
                    self.hold(v, w, 5.0, until=self.contact_for(1.5))
                    self.reset_manoeuvre()
        elif p == 'grass':
            for v in (1.0, 1.25):
                self.hold(v, 0.0, 9.0 / v)           # 9 m: from concrete (x = -6) to grass (x = 3) or back
                self.hold(0.0, 0.0, 0.5)
                self.hold(0.0, 1.0, math.pi / 1.0 * 1.1)  # about 180 deg (skid-steer lags the command)
                self.hold(0.0, 0.0, 0.5)
        elif p == 'tall':
            for _ in range(1):
                self.hold(1.0, 0.0, 5.5)  # x 0 -> 5.5 m, through the band at 3..4 m
                self.hold(0.0, 0.0, 0.5)
                self.hold(0.0, 1.0, math.pi * 1.1)
                self.hold(0.0, 0.0, 0.5)
                self.hold(1.0, 0.0, 5.5)
                self.hold(0.0, 0.0, 0.5)
                self.hold(0.0, 1.0, math.pi * 1.1)
                self.hold(0.0, 0.0, 0.5)
        elif p == 'thick':
            for _ in range(self.cycles):
                self.hold(1.0, 0.0, 0.8)
                self.hold(1.0, 0.0, 10.0, until=self.contact_for(1.5))
                self.reset_manoeuvre(0.2, 0.5)
        else:
            raise ValueError('unknown pattern %r' % p)
        self.hold(0.0, 0.0, 1.0)


if __name__ == '__main__':
    rospy.init_node('test_bag_driver')
    Driver().run()
