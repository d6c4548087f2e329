#!/usr/bin/env python3
"""`rosrun badgr_drivers relabel` (roslaunch badgr_drivers relabel.launch) end to end, each run on its own
master, on bags made here from thick_grass.bag:

- the bag with stale events added: exit 0, every original message kept (the player waits for the recorder),
  stale events gone, fresh IMU events at 20 Hz;
- its IMU moved to /imu/data_raw and turned upside down: with imu_topic and imu_mounting_rpy given it labels
  the three stalls and no flip; without the mounting it refuses (exit 1, the message names the measurement
  and imu/mounting_rpy_rad) and records no event; without imu_topic it warns that /imu/data is not in the
  bag and fails (no fresh events);
- a truncated bag and an empty one: exit 1 with the reason, nothing left running;
- its IMU decimated to 8.3 Hz and reported in g: with imu_accel_units:=g it labels (bumpiness windows sized
  by time), warning once per detector with the measured rate.
"""
import os
import subprocess
import tempfile
import unittest

import rosbag
import rospkg
import rostest
from badgr_msgs.msg import Collision
from badgr_msgs.ports import free_port

BAGS = os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'test', 'bags')
SRC = os.path.join(BAGS, 'thick_grass.bag')


def relabel(*args):
    """Runs the relabel command on a private master; (exit status, output)."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    p = subprocess.run(['rosrun', 'badgr_drivers', 'relabel'] + list(args), env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=200)
    return p.returncode, p.stdout


def _serialize(m):
    import io
    b = io.BytesIO()
    m.serialize(b)
    return b.getvalue()


def episodes(stamped_kinds, merge_s=0.3):
    """[(start, end, kind)] of the runs of one non-NONE kind (gaps up to merge_s joined)."""
    out = []
    for t, k in stamped_kinds:
        if k == Collision.KIND_NONE:
            continue
        if out and out[-1][2] == k and t - out[-1][1] <= merge_s:
            out[-1][1] = t
        else:
            out.append([t, t, k])
    return [tuple(e) for e in out]


def counts(path):
    with rosbag.Bag(path) as bag:
        return {k.lstrip('/'): v.message_count for k, v in bag.get_type_and_topic_info().topics.items()}


def events(path):
    with rosbag.Bag(path) as bag:
        return [m for _, m, _ in bag.read_messages(topics=['/events/collision', 'events/collision'])]


class RelabelTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='badgr_relabel_')
        cls.stale = os.path.join(cls.tmp, 'stale.bag')
        cls.flipped = os.path.join(cls.tmp, 'flipped_raw.bag')
        cls.slow_g = os.path.join(cls.tmp, 'slow_g.bag')
        n_imu = 0
        # stale: thick grass plus an events/collision stream that always says "collision, LIDAR";
        # flipped_raw: the IMU on imu/data_raw, mounted upside down (roll pi: y and z change sign)
        with rosbag.Bag(SRC) as ib, rosbag.Bag(cls.stale, 'w') as sb, rosbag.Bag(cls.flipped, 'w') as fb, \
                rosbag.Bag(cls.slow_g, 'w') as gb:
            for topic, m, t in ib.read_messages():
                sb.write(topic, m, t)
                if topic != 'imu/data':
                    gb.write(topic, m, t)
                else:
                    # slow_g: every 12th sample of the 100 Hz IMU (8.3 Hz), acceleration in g
                    if n_imu % 12 == 0:
                        g = type(m)()
                        g.deserialize(_serialize(m))
                        a = g.linear_acceleration
                        a.x, a.y, a.z = a.x / 9.80665, a.y / 9.80665, a.z / 9.80665
                        gb.write(topic, g, t)
                    n_imu += 1
                if topic == 'scan':
                    c = Collision(header=m.header, collision=True, source=Collision.SOURCE_LIDAR,
                                  kind=Collision.KIND_CLOSE)
                    sb.write('events/collision', c, t)
                if topic == 'imu/data':
                    for v in (m.linear_acceleration, m.angular_velocity):
                        v.y, v.z = -v.y, -v.z
                    fb.write('imu/data_raw', m, t)
                else:
                    fb.write(topic, m, t)
            cls.duration = ib.get_end_time() - ib.get_start_time()
        cls.input_counts = counts(SRC)

    def test_1_stale_events_replaced_nothing_lost(self):
        out = os.path.join(self.tmp, 'out.bag')
        rc, log = relabel('bag:=' + self.stale, 'out:=' + out, 'detector:=imu', 'rate:=4')
        self.assertEqual(rc, 0, log[-3000:])
        got = counts(out)
        # every original message is kept: the player starts once the recorder listens
        for t in ('scan', 'imu/data', 'odometry/filtered', 'cmd_vel', 'sim/ground_truth/state'):
            self.assertEqual(got.get(t), self.input_counts[t], '%s: %s' % (t, sorted(got.items())))
        self.assertFalse([t for t in got if 'old_events' in t or t in ('clock', 'rosout')], sorted(got))
        fresh = events(out)
        self.assertTrue(fresh and all(m.source == Collision.SOURCE_IMU for m in fresh))
        # 20 Hz of IMU time over the whole bag (a message per 0.05 s boundary the IMU stamps cross)
        self.assertGreater(len(fresh), 0.95 * 20 * self.duration)
        self.assertGreater(got['events/bumpiness'], 0.95 * 20 * self.duration)
        n_coll = sum(1 for m in fresh if m.collision)
        self.assertGreater(n_coll, 0)  # three stalls in thick grass
        self.assertLess(n_coll, 0.5 * len(fresh))
        self.__class__.upright = [(m.header.stamp.to_sec(), m.kind) for m in fresh]

    def test_2_upside_down_imu_on_data_raw_labels_with_its_mounting(self):
        out = os.path.join(self.tmp, 'flipped_out.bag')
        rc, log = relabel('bag:=' + self.flipped, 'out:=' + out, 'detector:=imu', 'rate:=4',
                          'imu_topic:=/imu/data_raw', 'imu_mounting_rpy:=[3.14159265, 0, 0]')
        self.assertEqual(rc, 0, log[-3000:])
        fresh = events(out)
        self.assertFalse([m for m in fresh if m.kind == Collision.KIND_FLIP])
        stuck = [m for m in fresh if m.kind == Collision.KIND_STUCK]
        self.assertGreater(len(stuck), 0)
        # The same labels as the upright IMU on imu/data (test 1): the same collision episodes, each within
        # 0.15 s (cmd_vel has no stamp and is dated on arrival, so a stall onset can move by a message or
        # two between replays).
        if hasattr(self, 'upright'):
            mine = episodes([(m.header.stamp.to_sec(), m.kind) for m in fresh])
            ref = episodes(self.upright)
            self.assertEqual(len(mine), len(ref), (mine, ref))
            for (a0, a1, ak), (b0, b1, bk) in zip(mine, ref):
                self.assertEqual(ak, bk, (mine, ref))
                self.assertLess(abs(a0 - b0), 0.15, (mine, ref))
                self.assertLess(abs(a1 - b1), 0.15, (mine, ref))

    def test_3_upside_down_imu_without_mounting_is_refused(self):
        out = os.path.join(self.tmp, 'refused.bag')
        rc, log = relabel('bag:=' + self.flipped, 'out:=' + out, 'detector:=imu', 'rate:=4',
                          'imu_topic:=/imu/data_raw')
        self.assertEqual(rc, 1, log[-3000:])
        self.assertIn('gravity check failed', log)
        self.assertIn('upside down', log)
        self.assertIn('imu/mounting_rpy_rad', log)
        self.assertIn('177 deg from +z', log)  # what was measured: (0.58, -0.01, -9.73) m/s^2
        self.assertFalse(events(out))  # nothing labelled
        self.assertEqual(counts(out).get('events/bumpiness', 0), 0)

    def test_4_imu_topic_not_in_the_bag_warns_and_fails(self):
        out = os.path.join(self.tmp, 'nothing.bag')
        rc, log = relabel('bag:=' + self.flipped, 'out:=' + out, 'detector:=imu', 'rate:=4')
        self.assertEqual(rc, 1, log[-3000:])
        self.assertIn('/imu/data, which is not in the bag', log)
        self.assertIn('/imu/data_raw', log)  # the bag's Imu topic is named as the hint
        self.assertIn('imu_topic:=', log)
        self.assertIn('no publisher on /imu/data', log)
        self.assertIn('no fresh events/bumpiness', log)

    def test_5_truncated_and_empty_bags_fail(self):
        data = open(self.stale, 'rb').read()
        trunc = os.path.join(self.tmp, 'truncated.bag')
        with open(trunc, 'wb') as f:
            f.write(data[:len(data) // 2])
        rc, log = relabel('bag:=' + trunc, 'out:=' + os.path.join(self.tmp, 't_out.bag'))
        self.assertEqual(rc, 1, log[-3000:])
        self.assertIn('truncated.bag', log)
        self.assertIn('reindex', log)
        empty = os.path.join(self.tmp, 'empty.bag')
        rosbag.Bag(empty, 'w').close()
        rc, log = relabel('bag:=' + empty, 'out:=' + os.path.join(self.tmp, 'e_out.bag'))
        self.assertEqual(rc, 1, log[-3000:])
        self.assertIn('holds no messages', log)
        rc, log = relabel('bag:=' + os.path.join(self.tmp, 'nope.bag'))
        self.assertEqual(rc, 1, log[-3000:])
        self.assertIn('no such bag', log)

    def test_6_slow_imu_in_g_labels_with_its_units_and_a_rate_warning(self):
        out = os.path.join(self.tmp, 'slow_out.bag')
        rc, log = relabel('bag:=' + self.slow_g, 'out:=' + out, 'detector:=imu', 'rate:=4',
                          'imu_accel_units:=g')
        self.assertEqual(rc, 0, log[-3000:])
        # bumpiness: a 0.5 s window holds 4 samples at 8.3 Hz (min_samples 5): sized by time, it labels
        warning = 'a 0.500 s window holds at most 4 samples, below min_samples 5'
        self.assertEqual(log.count(warning), 1, log[-3000:])  # once per run
        self.assertIn('IMU at 8.3 Hz', log)
        self.assertIn('the impact window is sized by time', log)
        with rosbag.Bag(out) as bag:
            bumps = [m for _, m, _ in bag.read_messages(topics=['/events/bumpiness', 'events/bumpiness'])]
        self.assertGreater(len(bumps), 0.9 * 8.3 * self.duration)  # one per IMU sample crossing 1/20 s
        self.assertTrue(any(m.bumpy for m in bumps))  # thick grass is bumpy in parts (0.17: drivers README)
        self.assertFalse([m for m in events(out) if m.kind == Collision.KIND_FLIP])


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'relabel_checker', RelabelTest)
