#!/usr/bin/env python3
"""Runs `roslaunch badgr relabel.launch` on a copy of thick_grass.bag that carries stale events and checks
the output bag: the launch exits by itself when playback ends, the original topics are kept, the old
events/* are gone and fresh ones (from the IMU detector) are there."""
import os
import random
import subprocess
import tempfile
import unittest

import rosbag
import rospkg
import rostest
from badgr_msgs.msg import Collision


class RelabelTest(unittest.TestCase):
    def test_relabel(self):
        bags = os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'test', 'bags')
        tmp = tempfile.mkdtemp(prefix='badgr_relabel_')
        src = os.path.join(tmp, 'in.bag')
        out = os.path.join(tmp, 'out.bag')
        # Input: the thick-grass bag plus a stale events/collision stream that always says "collision, LIDAR".
        with rosbag.Bag(os.path.join(bags, 'thick_grass.bag')) as ib, rosbag.Bag(src, 'w') as ob:
            for topic, m, t in ib.read_messages():
                ob.write(topic, m, t)
                if topic == 'scan':
                    c = Collision(header=m.header, collision=True, source=Collision.SOURCE_LIDAR,
                                  kind=Collision.KIND_CLOSE)
                    ob.write('events/collision', c, t)
            duration = ib.get_end_time() - ib.get_start_time()
        port = random.randint(11400, 11999)
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
        proc = subprocess.run(['roslaunch', '-p', str(port), 'badgr', 'relabel.launch', 'bag:=' + src,
                               'out:=' + out, 'detector:=imu', 'rate:=4', 'start_delay:=2'],
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=150)
        self.assertEqual(proc.returncode, 0, proc.stdout[-3000:])
        with rosbag.Bag(out) as bag:
            topics = bag.get_type_and_topic_info().topics
            counts = {k.lstrip('/'): v.message_count for k, v in topics.items()}
            fresh = [m for _, m, _ in bag.read_messages(topics=['/events/collision', 'events/collision'])]
        for t in ('scan', 'imu/data', 'odometry/filtered', 'cmd_vel', 'sim/ground_truth/state',
                  'events/collision', 'events/bumpiness'):
            self.assertIn(t, counts, 'missing %s in %s' % (t, sorted(counts)))
        self.assertFalse([t for t in counts if 'old_events' in t or t in ('clock', 'rosout')], sorted(counts))
        # Fresh events only: every one from the IMU detector, 20 Hz over most of the bag (the first
        # moments before the recorder subscribed may be missing).
        self.assertTrue(all(m.source == Collision.SOURCE_IMU for m in fresh))
        self.assertGreater(len(fresh), 0.8 * 20 * duration)
        self.assertGreater(counts['events/bumpiness'], 0.8 * 20 * duration)
        # The thick-grass bag has three stalls: some fresh events say collision, most do not.
        n_coll = sum(1 for m in fresh if m.collision)
        self.assertGreater(n_coll, 0)
        self.assertLess(n_coll, 0.5 * len(fresh))


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'relabel_checker', RelabelTest)
