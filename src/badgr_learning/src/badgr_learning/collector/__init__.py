"""Autonomous data collection (BADGR Algorithm 1, lines 1-10).

* :mod:`.random_walk`: the time-correlated random-walk policy and its exact stationary statistics.
* :mod:`.state_machine`: the collector: random walk, reset manoeuvres with escalation, flips, staleness.
* :mod:`.params`: the node's parameters split and checked.
* :mod:`.node`: the ROS shell (the only module here that imports rospy; not imported by this package).
"""
from .random_walk import AxisConfig, RandomWalk, RandomWalkConfig, axis_stats, stationary_stats  # noqa: F401
from .state_machine import CollectorConfig, CollectorStateMachine, State  # noqa: F401
