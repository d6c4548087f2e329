#!/usr/bin/env python3
"""rostest checker of the terrain a closed-loop run drives on (ground truth from sim/ground_truth/state).

Passes when the planner reports goal_reached within ~timeout_s of sim time, the robot never touches a solid
obstacle, its true position is then within ~true_radius_m of the goal, and at least ~min_fraction of its
ground-truth path, from the first plan to the goal, lies on terrain class ~terrain.

The path is measured as badgr_eval's episode monitor measures an experiment's (records' terrain_fraction):
the true position every ~path_step_m of travel, each segment counted on the terrain under its end point, from
the planner's first Plan on. So a rostest and an experiment of the same world judge the same fraction.

~goal_x, ~goal_y:  the goal in the world frame [m] (the point the launch file gives as lat,lon)
~terrain:          a SimGroundTruth TERRAIN_* class (0 concrete, 1 grass, ...), default 0
~min_fraction:     the least fraction of the path on it, default 0.9
~timeout_s:        sim time to reach the goal [s], default 90; ~true_radius_m default 3.0; ~path_step_m 0.1
"""
import collections
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Plan, SimGroundTruth

TERRAIN_NAMES = {0: 'concrete', 1: 'grass', 2: 'tall_grass', 3: 'thick_grass', 4: 'dirt'}


class PathTerrain:
    """The ground-truth path from the first plan on, metres per terrain class (as badgr_eval.outcome)."""

    def __init__(self, step_m=0.1):
        self.step_m = step_m
        self.last = None
        self.length_m = 0.0
        self.by_class = collections.Counter()

    def add(self, x, y, terrain):
        if self.last is None:
            self.last = (x, y)
            return
        d = math.hypot(x - self.last[0], y - self.last[1])
        if d >= self.step_m:
            self.last = (x, y)
            self.length_m += d
            self.by_class[int(terrain)] += d

    def fraction(self, terrain):
        return self.by_class[terrain] / self.length_m if self.length_m > 0 else 0.0

    def fractions(self):
        return {TERRAIN_NAMES.get(k, str(k)): round(v / self.length_m, 3)
                for k, v in sorted(self.by_class.items())} if self.length_m > 0 else {}


class SimTerrain(unittest.TestCase):
    def test_terrain_share(self):
        rospy.init_node('sim_terrain_checker')
        gx, gy = rospy.get_param('~goal_x'), rospy.get_param('~goal_y')
        terrain = int(rospy.get_param('~terrain', 0))
        min_fraction = float(rospy.get_param('~min_fraction', 0.9))
        timeout = rospy.get_param('~timeout_s', 90.0)
        true_radius = rospy.get_param('~true_radius_m', 3.0)
        path = PathTerrain(float(rospy.get_param('~path_step_m', 0.1)))
        st = {'contact': None, 'reached': None, 'pose': None, 'planning': False, 'plans': 0,
              'min_dist': math.inf}
        lock = threading.Lock()

        def gt(m):
            x, y = m.pose.position.x, m.pose.position.y
            with lock:
                st['pose'] = (x, y, m.header.stamp.to_sec())
                st['min_dist'] = min(st['min_dist'], math.hypot(x - gx, y - gy))
                if st['reached'] is None and st['contact'] is None:
                    if st['planning']:
                        path.add(x, y, m.terrain)
                    if m.in_contact:
                        st['contact'] = (m.contact_geom, x, y)

        def plan(m):
            with lock:
                st['plans'] += 1
                st['planning'] = True
                if m.goal_reached and st['reached'] is None:
                    st['reached'] = st['pose']

        rospy.Subscriber('sim/ground_truth/state', SimGroundTruth, gt)
        rospy.Subscriber('planner/plan', Plan, plan)
        wall_end = time.time() + 6 * timeout + 120  # wall-clock guard; the condition is in sim time
        while time.time() < wall_end and not rospy.is_shutdown():
            with lock:
                now = st['pose'][2] if st['pose'] else 0.0
                if st['reached'] or st['contact'] or now > timeout:
                    break
            time.sleep(0.1)
        with lock:
            share = path.fraction(terrain)
            ctx = (' [pose %s, closest %.2f m, plans %d, path %.1f m, terrain fractions %s]'
                   % (st['pose'], st['min_dist'], st['plans'], path.length_m, path.fractions()))
            rospy.loginfo('sim_terrain_checker: %.3f of the path on terrain %d%s', share, terrain, ctx)
        self.assertGreater(st['plans'], 0, 'the planner never planned' + ctx)
        self.assertIsNone(st['contact'], 'collided with %r' % (st['contact'],) + ctx)
        self.assertIsNotNone(st['reached'], 'goal not reached in %.0f s of sim time' % timeout + ctx)
        x, y, _ = st['reached']
        self.assertLess(math.hypot(x - gx, y - gy), true_radius,
                        'goal reported at (%.2f, %.2f), over %.1f m from it' % (x, y, true_radius) + ctx)
        self.assertGreaterEqual(share, min_fraction, '%.3f of the path on terrain %d %s, required >= %.2f'
                                % (share, terrain, TERRAIN_NAMES.get(terrain, ''), min_fraction) + ctx)


if __name__ == '__main__':
    rostest.rosrun('badgr', 'sim_terrain', SimTerrain, sys.argv)
