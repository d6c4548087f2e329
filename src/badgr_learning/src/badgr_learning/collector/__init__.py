"""Autonomous data collection (BADGR Algorithm 1, lines 1-10), ROS-free.

* :mod:`.random_walk`: the time-correlated random-walk policy and its exact stationary statistics.
* :mod:`.state_machine`: the collector: random walk, reset manoeuvres with escalation, flips, staleness.
"""
from .random_walk import AxisConfig, RandomWalk, RandomWalkConfig, axis_stats, stationary_stats  # noqa: F401
from .state_machine import CollectorConfig, CollectorStateMachine, State  # noqa: F401
