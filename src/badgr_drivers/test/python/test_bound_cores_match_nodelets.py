"""Label equivalence: a recorded test bag fed through the bound cores (badgr_drivers.cores) and through the
nodelets (`rosrun badgr_drivers relabel detector:=both`, on its own master) gives the same events.

The bound side reads the bag in record order with the parameters detectors.launch gives the nodelets
(config/detectors.yaml, then the sim profile): each scan, IMU sample and odometry message with its header
stamp, each cmd_vel (no stamp) dated by its record time, as the shell dates it on arrival (sim time, which
the player publishes from the record times). Stamps are compared in nanoseconds, as the nodelets publish
them (ros::Time::fromSec of the core's stamp). Slow: a ROS master and a replay of the whole bag.

Why exact equality holds on a ROS replay: cmd_vel is dated on arrival, and the nodelet sees it before or
after the IMU samples recorded at the same sim time depending on the delivery order. On wall_urban the
labels do not depend on that (test_bag_insensitive_to_command_arrival: commands 10 ms early or late give
the same events); on thick_grass a stall onset moves by one message when a command arrives 0.1 ms late, so
that bag could not be compared exactly.
"""
import math
import os
import subprocess
import tempfile

import pytest
import rosbag
import rospkg
from badgr_msgs.msg import Collision
from badgr_msgs.ports import free_port, own_master_env

from badgr_drivers import cores
from badgr_drivers.params import detector_params

pytestmark = pytest.mark.slow

PKG = rospkg.RosPack().get_path('badgr_drivers')
# wall_urban: LIDAR and IMU collisions against a wall, bumpiness on pavement (44.7 s, 4289 IMU samples)
BAG = os.path.join(PKG, 'test', 'bags', 'wall_urban.bag')


def to_sec(stamp):
    """ros::Time::toSec: sec + 1e-9 * nsec in doubles (the C++ shells' input to the cores)."""
    return float(stamp.secs) + 1e-9 * float(stamp.nsecs)


def to_ns(t_s):
    """ns of ros::Time::fromSec(t): floor for the seconds, round half away from zero for the nanoseconds."""
    sec = math.floor(t_s)
    nsec = int(math.floor((t_s - sec) * 1e9 + 0.5))
    return int(sec) * 1000000000 + nsec


def bound_events(bag_path, cmd_shift_s=0.0):
    """(LIDAR [(ns, kind)], IMU [(ns, kind)], bumpiness [(ns, bumpy)]) of the bound cores; cmd_shift_s moves
    each command's arrival (and date) against the other messages."""
    params, imu = detector_params('sim')
    lidar = cores.LidarCollisionEvents(params['lidar_collision_detector'])
    imu_coll = cores.ImuCollisionEvents(params['imu_collision_detector'], imu)
    bump = cores.BumpinessEvents(params['bumpiness_labeller'], imu)
    out_lidar, out_imu, out_bump = [], [], []
    with rosbag.Bag(bag_path) as bag:
        msgs = [(to_sec(t) + (cmd_shift_s if topic == 'cmd_vel' else 0.0), i, topic, m)
                for i, (topic, m, t) in enumerate(bag.read_messages(
                    topics=['scan', 'imu/data', 'odometry/filtered', 'cmd_vel']))]
    for arrival_s, _, topic, m in sorted(msgs, key=lambda x: x[:2]):
        if topic == 'scan':
            r = lidar.add_scan(m.angle_min, m.angle_increment, m.range_min, m.range_max, m.ranges)
            if r is not None:
                kind = cores.KIND_CLOSE if r.collision else Collision.KIND_NONE
                out_lidar.append((m.header.stamp.to_nsec(), kind))
        elif topic == 'imu/data':
            a = (m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z)
            w = (m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z)
            t_s = to_sec(m.header.stamp)
            out_imu += [(to_ns(r.stamp_s), int(r.kind)) for r in imu_coll.add_imu(t_s, a, w)]
            out_bump += [(to_ns(r.newest_stamp_s), r.bumpy) for r in bump.add_imu(t_s, a, w)]
        elif topic == 'odometry/filtered':
            imu_coll.add_odometry(to_sec(m.header.stamp), m.twist.twist.linear.x)
        else:
            imu_coll.add_command(arrival_s, m.linear.x)
    return out_lidar, out_imu, out_bump


def nodelet_events(bag_path, tmp):
    """The same three lists from `rosrun badgr_drivers relabel detector:=both` (its output bag)."""
    out = os.path.join(tmp, 'relabelled.bag')
    env = own_master_env(free_port(), ros_home=os.path.join(tmp, 'ros_home'))
    p = subprocess.run(['rosrun', 'badgr_drivers', 'relabel', 'bag:=' + bag_path, 'out:=' + out,
                        'detector:=both', 'compression:='], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-3000:]
    out_lidar, out_imu, out_bump = [], [], []
    with rosbag.Bag(out) as bag:
        for topic, m, _ in bag.read_messages(topics=['/events/collision', '/events/bumpiness']):
            if topic == '/events/bumpiness':
                out_bump.append((m.header.stamp.to_nsec(), m.bumpy))
            elif m.source == Collision.SOURCE_LIDAR:
                out_lidar.append((m.header.stamp.to_nsec(), m.kind))
            else:
                out_imu.append((m.header.stamp.to_nsec(), m.kind))
    # One callback thread per subscription: order the messages by stamp as the cores produce them.
    return sorted(out_lidar), sorted(out_imu), sorted(out_bump)


@pytest.fixture(scope='module')
def both():
    with tempfile.TemporaryDirectory(prefix='badgr_bound_cores_') as tmp:
        yield bound_events(BAG), nodelet_events(BAG, tmp)


def test_lidar_events_identical(both):
    (mine, _, _), (ref, _, _) = both
    # one message per usable scan (447 in the bag), some of them collisions with the wall
    assert len(ref) > 400 and any(k == cores.KIND_CLOSE for _, k in ref)
    assert mine == ref


def test_imu_collision_events_identical(both):
    (_, mine, _), (_, ref, _) = both
    # 20 Hz of IMU time over 44.7 s: about 894 messages, the wall impacts among them
    assert len(ref) > 850 and any(k != Collision.KIND_NONE for _, k in ref)
    assert mine == ref


def test_bumpiness_events_identical(both):
    (_, _, mine), (_, _, ref) = both
    assert len(ref) > 850
    assert mine == ref


def test_bag_insensitive_to_command_arrival():
    # No ROS: the bound cores alone, commands delivered 10 ms (one IMU period at 100 Hz) early or late.
    _, ref, _ = bound_events(BAG)
    assert any(k != Collision.KIND_NONE for _, k in ref)
    for shift_s in (-0.01, 0.01):
        assert bound_events(BAG, cmd_shift_s=shift_s)[1] == ref
