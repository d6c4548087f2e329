#!/usr/bin/env python3
"""rostest checker: planner_node refuses to start on a missing model, on a mismatching model.json and on
bad parameters: it exits with status 1 after a FATAL naming the cause, and never publishes cmd_vel.

The checker starts each planner itself (FATAL messages on /rosout are not latched, so a subscriber could
miss them); parameters are given as private _name:=value arguments.
"""
import os
import subprocess
import sys
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import Twist

PKG = rospkg.RosPack().get_path('badgr_planner')
# The action limits have no default in the planner (config/planner.yaml or the robot profile sets them);
# the runs below give them as the launch file would.
LIMITS = ('_linear_min_mps:=0.75', '_linear_max_mps:=1.25', '_angular_min_radps:=-1.0',
          '_angular_max_radps:=1.0')


def planner_exe():
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        path = os.path.join(prefix, 'lib', 'badgr_planner', 'planner_node')
        if prefix and os.access(path, os.X_OK):
            return path
    raise AssertionError('planner_node not found under CMAKE_PREFIX_PATH')


class PlannerRefuses(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('planner_refusal_checker')
        cls.cmds = []
        rospy.Subscriber('refused/cmd_vel', Twist, cls.cmds.append)

    runs = 0

    def run_planner(self, *params, limits=LIMITS):
        # A fresh node name per run: private parameters given as _name:=value stay on the server.
        PlannerRefuses.runs += 1
        args = [planner_exe(), '__name:=planner_%d' % self.runs, '__ns:=/refused']
        args += list(limits) + list(params)
        res = subprocess.run(args, capture_output=True, text=True, timeout=60)
        return res.returncode, res.stdout + res.stderr

    def test_missing_model(self):
        rc, out = self.run_planner('_policy:=badgr', '_model:=%s/test/models/no_such_model/model.pt' % PKG)
        self.assertEqual(rc, 1, out)
        self.assertIn('refuses to start', out)
        self.assertIn('does not exist', out)

    def test_mismatching_model_json(self):
        rc, out = self.run_planner('_policy:=badgr', '_model:=%s/test/models/mismatch/model.pt' % PKG,
                                   '_horizon:=8')
        self.assertEqual(rc, 1, out)
        self.assertIn('does not match', out)
        self.assertIn('horizon 10', out)

    def test_horizon_0_takes_the_models(self):
        # ~horizon 0 (the default) plans over model.json's H 10: the contract check passes and the planner
        # stops only at the model file itself, which is not TorchScript.
        rc, out = self.run_planner('_policy:=badgr', '_model:=%s/test/models/mismatch/model.pt' % PKG)
        self.assertEqual(rc, 1, out)
        self.assertIn("planning over the model's horizon, 10 steps", out)
        self.assertNotIn('does not match', out)
        rc, out = self.run_planner('_policy:=lidar', '_horizon:=-1')
        self.assertEqual(rc, 1, out)
        self.assertIn("horizon must be >= 1, or 0 for the model's", out)

    def test_bad_parameters(self):
        cases = [
            (('_policy:=lidar', '_beta:=1.5'), 'beta must be in [0, 1]'),
            (('_policy:=fast',), 'policy must be badgr, lidar or naive'),
            (('_policy:=lidar', '_goal:=91,0'), 'latitude outside'),
            # a wrong type is refused, not silently replaced by the default
            (('_policy:=lidar', '_gamma:=fifty'), 'gamma is not a number'),
            (('_policy:=lidar', '_num_samples:=many'), 'num_samples has the wrong type'),
            (('_policy:=lidar', '_precision:=fp16'), 'precision must be auto, fp32 or bf16'),
            (('_policy:=lidar', '_precision:=int8'), 'slower than fp32'),
            # each part of the settings refuses its own bad value, by name
            (('_policy:=lidar', '_alpha_bumpy:=-1.0'), 'alpha_bumpy must be finite and >= 0'),
            (('_policy:=lidar', '_goal_angle_form:=step'), "goal_angle_form must be 'linear' or 'sigmoid'"),
            (('_policy:=lidar', '_goal_angle_form:=sigmoid', '_goal_sigmoid_scale:=0.0'),
             'goal_sigmoid_scale must be in [1, 1000] (got 0)'),
            (('_policy:=lidar', '_goal_sigmoid_center:=1.5'), 'goal_sigmoid_center must be in [0, 1]'),
            (('_policy:=lidar', '_recovery_backup_mps:=0.0'), 'recovery_backup_mps must be > 0'),
            (('_policy:=naive', '_naive_gain:=0.0'), 'naive_gain must be finite and > 0'),
            (('_policy:=lidar', '_rate:=60.0'), 'rate must be in (0, 50] Hz'),
        ]
        for params, message in cases:
            rc, out = self.run_planner(*params)
            self.assertEqual(rc, 1, out)
            self.assertIn(message, out)

    def test_action_limits_are_required(self):
        rc, out = self.run_planner('_policy:=lidar', limits=LIMITS[:3])
        self.assertEqual(rc, 1, out)
        self.assertIn('angular_max_radps is required', out)

    def test_zz_no_command_was_published(self):
        self.assertEqual(self.cmds, [])


if __name__ == '__main__':
    rostest.rosrun('badgr_planner', 'planner_refuses', PlannerRefuses, sys.argv)
