"""relabel's output check: a recording that lost messages of a replayed topic is an error (by counts)."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'relabel_supervisor.py')


@pytest.fixture(scope='module')
def sup():
    spec = importlib.util.spec_from_file_location('relabel_supervisor', SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


IN = {'/imu/data': ('sensor_msgs/Imu', 30003), '/odometry/filtered': ('nav_msgs/Odometry', 15001),
      '/camera/image_raw': ('sensor_msgs/Image', 3000), '/events/collision': ('badgr_msgs/Collision', 6001),
      '/events/bumpiness': ('badgr_msgs/Bumpiness', 6001), '/rosout': ('rosgraph_msgs/Log', 12)}


def test_a_complete_recording_passes_whatever_the_slashes(sup):
    # fresh events may number anything; the old ones and /rosout are not recorded
    out = {'imu/data': 30003, '/odometry/filtered': 15001, 'camera/image_raw': 3000, 'events/collision': 5990}
    assert sup.lost_messages(IN, out) == []


def test_lost_imu_and_odometry_are_named_with_their_counts(sup):
    # the figures of a relabel at rate 10 on a busy 2-core machine
    out = {'/imu/data': 29070, '/odometry/filtered': 14896, '/camera/image_raw': 3000}
    assert sup.lost_messages(IN, out) == [('/imu/data', 29070, 30003), ('/odometry/filtered', 14896, 15001)]
    assert sup.lost_messages(IN, {}) == [('/camera/image_raw', 0, 3000), ('/imu/data', 0, 30003),
                                         ('/odometry/filtered', 0, 15001)]
