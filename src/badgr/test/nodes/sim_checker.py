#!/usr/bin/env python3
"""rostest checker of closed-loop navigation in the simulator (ground truth from sim/ground_truth/state).

~expect: 'reach'   the planner reports goal_reached within ~timeout_s of sim time, the robot never
                   touches a solid obstacle, and its true position is then within ~true_radius_m of the goal;
         'collide' the robot touches an obstacle and does not reach the goal within ~timeout_s;
         'avoid'   until the goal is reached or ~timeout_s, the robot never touches a solid obstacle (use
                   with ~avoid_terrain), and it comes within ~max_closest_m of the goal (so a robot that
                   never moves fails).
~goal_x, ~goal_y: the goal in the world frame [m] (the same point the launch file gives as lat,lon).
~require_terrain: with 'reach', a SimGroundTruth TERRAIN_* class the robot must have driven over on the
                  way (e.g. 2 = tall grass: the learned policy drives through it); -1 (default) = none.
~avoid_terrain:   a terrain class the robot must never enter (e.g. 2: the LIDAR policy treats tall grass
                  as an obstacle); -1 (default) = none.
~max_closest_m:   with 'avoid', the closest the robot's true position must come to the goal [m] (required:
                  'avoid' passes nothing without it).
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from badgr_msgs.msg import Plan, SimGroundTruth


class SimNavigation(unittest.TestCase):
    def test_navigation(self):
        rospy.init_node('sim_checker')
        expect = rospy.get_param('~expect')
        gx, gy = rospy.get_param('~goal_x'), rospy.get_param('~goal_y')
        timeout = rospy.get_param('~timeout_s', 90.0)
        true_radius = rospy.get_param('~true_radius_m', 3.0)
        require_terrain = rospy.get_param('~require_terrain', -1)
        avoid_terrain = rospy.get_param('~avoid_terrain', -1)
        max_closest = rospy.get_param('~max_closest_m') if expect == 'avoid' else None
        st = {'contact': None, 'reached': None, 'pose': None, 'min_dist': float('inf'), 'plans': 0,
              'terrains': set(), 'states': {}, 'stop_reasons': set(), 'min_rate_hz': float('inf'),
              'max_planning_ms': 0.0}

        lock = threading.Lock()   # the sets and dicts below are read (formatted) while callbacks still run

        def gt(m):
            st['pose'] = (m.pose.position.x, m.pose.position.y, m.header.stamp.to_sec())
            if st['reached'] is None:
                with lock:
                    st['terrains'].add(m.terrain)
            st['min_dist'] = min(st['min_dist'], math.hypot(m.pose.position.x - gx, m.pose.position.y - gy))
            if m.in_contact and st['contact'] is None:
                st['contact'] = (m.contact_geom, m.pose.position.x, m.pose.position.y)

        def plan(m):
            st['plans'] += 1
            with lock:
                st['states'][m.state] = st['states'].get(m.state, 0) + 1
                if m.stop_reason:
                    st['stop_reasons'].add(m.stop_reason)
            if st['plans'] > 8:   # the rate is measured over the last second: skip the first plans
                st['min_rate_hz'] = min(st['min_rate_hz'], m.rate_hz)
            st['max_planning_ms'] = max(st['max_planning_ms'], m.planning_time_ms)
            if m.goal_reached and st['reached'] is None:
                st['reached'] = st['pose']

        rospy.Subscriber('sim/ground_truth/state', SimGroundTruth, gt)
        rospy.Subscriber('planner/plan', Plan, plan)
        wall_end = time.time() + 6 * timeout + 120  # wall-clock guard; the condition is in sim time
        while time.time() < wall_end and not rospy.is_shutdown():
            now = st['pose'][2] if st['pose'] else 0.0
            if st['reached'] or now > timeout or (expect == 'collide' and st['contact']):
                break
            time.sleep(0.1)
        with lock:
            rospy.loginfo('sim_checker: %r', st)
            states, reasons = dict(st['states']), sorted(st['stop_reasons'])
        # every failure message carries the episode's state, so the test's XML (and CI's log of it) says
        # what happened: the last true pose, the plan states seen (Plan.STATE_* -> count), the lowest
        # planner rate and the slowest planning step
        ctx = (' [pose %s, closest %.2f m, plans %d, states %s, stop reasons %s, min rate %.2f Hz, '
               'max planning %.0f ms]' % (st['pose'], st['min_dist'], st['plans'], states, reasons,
                                          st['min_rate_hz'], st['max_planning_ms']))
        self.assertGreater(st['plans'], 0, 'the planner never planned' + ctx)
        if expect == 'reach':
            self.assertIsNotNone(st['reached'], 'goal not reached in %.0f s of sim time' % timeout + ctx)
            self.assertIsNone(st['contact'], 'collided with %r' % (st['contact'],) + ctx)
            x, y, _ = st['reached']
            self.assertLess(math.hypot(x - gx, y - gy), true_radius, 'goal reported at (%.2f, %.2f), true '
                            'distance over %.1f m' % (x, y, true_radius) + ctx)
            if require_terrain >= 0:
                self.assertIn(require_terrain, st['terrains'],
                              'never drove over terrain %d' % require_terrain + ctx)
        elif expect == 'avoid':
            self.assertIsNone(st['contact'], 'collided with %r' % (st['contact'],) + ctx)
            self.assertLess(st['min_dist'], max_closest, 'came no closer than %.2f m to the goal (required < '
                            '%.2f m)' % (st['min_dist'], max_closest) + ctx)
        else:
            self.assertIsNotNone(st['contact'], 'expected a collision' + ctx)
            self.assertIsNone(st['reached'], ctx)
        if avoid_terrain >= 0:
            self.assertNotIn(avoid_terrain, st['terrains'], 'drove over terrain %d' % avoid_terrain + ctx)


if __name__ == '__main__':
    rostest.rosrun('badgr_planner', 'sim_navigation', SimNavigation, sys.argv)
