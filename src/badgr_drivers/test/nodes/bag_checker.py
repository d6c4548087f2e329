#!/usr/bin/env python3
"""Replays one simulator bag through the detectors and scores them against the simulator's ground truth.

The bag is played by `rosbag play --clock --pause` (started by the .test file); this checker waits until
the detectors are up, unpauses the player, collects events/collision and events/bumpiness until the
clock reaches the end of the bag, then reads the ground truth from the bag file itself and computes
precision and recall with event_matching (definitions in doc/measurements.md, "Detectors on replayed bags
vs ground truth"):

- LIDAR: ground truth = sim/ground_truth/state in_contact episodes (gaps <= 0.5 s merged);
  a detection matches within [start - 1.0 s, end + 1.0 s] (the LIDAR fires before contact).
- IMU: ground truth = "blocked" episodes: commanded |v| >= 0.2 m/s while the true speed is below
  0.1 m/s for >= 0.3 s (gaps <= 0.5 s merged), or flipped; a detection matches within [start - 0.5 s,
  end + 1.0 s]. Recall is over those episodes; for precision a detection during a true contact
  episode (any command) also counts as matched.
- Bumpiness: per message: ground truth bumpy = terrain GRASS; scored only while driving (true speed
  > 0.5 m/s over the window), off contact, and with one terrain class over the last 1 s.

~expect: space-separated checks: lidar_pr imu_pr bump_pr (precision and recall >= ~min_score),
lidar_fires, lidar_silent, imu_silent, relay_scan (the Jackal adapter's scan relay delivers).
"""
import json
import os
import sys
import threading
import time
import unittest

import rosbag
import rosgraph
import rospy
import rostest
from badgr_msgs.msg import Bumpiness, Collision, SimGroundTruth
from nodelet.srv import NodeletList
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_srvs.srv import SetBool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import event_matching as em  # noqa: E402


def read_truth(path):
    gt, cmd = [], []
    with rosbag.Bag(path) as bag:
        for topic, m, t in bag.read_messages(topics=['sim/ground_truth/state', 'cmd_vel']):
            if topic == 'cmd_vel':
                cmd.append((t.to_sec(), m.linear.x))
            else:
                gt.append((m.header.stamp.to_sec(), m))
        end = bag.get_end_time()
    return gt, cmd, end


def commanded(cmd, t, timeout_s=0.5):
    """Commanded linear speed at t (0 when the newest command is older than the base's timeout)."""
    lo = [c for c in cmd if c[0] <= t]
    if not lo or t - lo[-1][0] > timeout_s:
        return 0.0
    return lo[-1][1]


class BagTest(unittest.TestCase):
    def test_bag(self):
        rospy.init_node('bag_checker')
        bag_path = rospy.get_param('~bag')
        expect = rospy.get_param('~expect', '').split()
        min_score = float(rospy.get_param('~min_score', 0.95))
        manager = rospy.get_param('~manager', '')
        nodes = rospy.get_param('~nodes', '').split()
        inputs = rospy.get_param('~inputs', 'scan imu/data odometry/filtered cmd_vel').split()
        lock = threading.Lock()
        lidar, imu, bump, clock, relayed = [], [], [], [0.0], [0]

        def on_collision(m):
            with lock:
                (lidar if m.source == Collision.SOURCE_LIDAR else imu).append((m.header.stamp.to_sec(), m))

        def on_bump(m):
            with lock:
                bump.append((m.header.stamp.to_sec(), m))

        def on_clock(m):
            clock[0] = m.clock.to_sec()

        def on_relay(_):
            relayed[0] += 1
        rospy.Subscriber('events/collision', Collision, on_collision, queue_size=1000)
        rospy.Subscriber('events/bumpiness', Bumpiness, on_bump, queue_size=1000)
        rospy.Subscriber('/clock', Clock, on_clock, queue_size=10)
        rospy.Subscriber('sim/ground_truth/state', SimGroundTruth, lambda m: None, queue_size=1)
        if 'relay_scan' in expect:
            rospy.Subscriber('scan', LaserScan, on_relay, queue_size=10)

        # Wait (wall clock: /clock is paused) until the detectors are up and subscribed to every input.
        master = rosgraph.Master('/bag_checker')
        deadline = time.monotonic() + 60.0  # wall clock: sim time is frozen until the player runs

        def ready():
            if manager:
                try:
                    rospy.wait_for_service(manager + '/list', 0.5)
                    loaded = rospy.ServiceProxy(manager + '/list', NodeletList)().nodelets
                except (rospy.ROSException, rospy.ServiceException):
                    return False
                if not all(n in loaded for n in nodes):
                    return False
            subs = {topic: set(ns) for topic, ns in master.getSystemState()[1]}
            return all(subs.get(rospy.resolve_name(t)) for t in inputs)
        while not ready():
            self.assertLess(time.monotonic(), deadline, 'detectors did not come up (nodes %s, inputs %s)'
                            % (nodes, inputs))
            time.sleep(0.1)
        rospy.wait_for_service('player/pause_playback', 30.0)
        rospy.ServiceProxy('player/pause_playback', SetBool)(False)

        gt, cmd, end = read_truth(bag_path)
        limit = time.monotonic() + 200.0
        while clock[0] < end - 0.05:
            self.assertLess(time.monotonic(), limit, 'playback did not reach the end of the bag '
                            '(clock %.2f, end %.2f)' % (clock[0], end))
            time.sleep(0.05)
        # The last events follow the last clock tick within a few callbacks.
        settle = time.monotonic() + 3.0
        while time.monotonic() < settle:
            with lock:
                if bump and bump[-1][0] >= end - 0.2 and (not imu or imu[-1][0] >= end - 0.2):
                    break
            time.sleep(0.05)

        with lock:
            lidar_s, imu_s, bump_s = list(lidar), list(imu), list(bump)

        def max_gap(msgs):
            ts = sorted(t for t, _ in msgs)
            return round(max((b - a for a, b in zip(ts, ts[1:])), default=0.0), 3)
        report = {'bag': os.path.basename(bag_path), 'lidar_msgs': len(lidar_s), 'imu_msgs': len(imu_s),
                  'bumpiness_msgs': len(bump_s),
                  'max_gap_s': {'lidar': max_gap(lidar_s), 'imu': max_gap(imu_s),
                                'bumpiness': max_gap(bump_s)}}

        # LIDAR vs contact episodes.
        contact = em.episodes([(t, m.in_contact) for t, m in gt], merge_gap_s=0.5)
        lidar_ep = em.episodes([(t, m.collision) for t, m in lidar_s], merge_gap_s=0.3)
        p, r, md, mt = em.match(lidar_ep, contact, before_s=1.0, after_s=1.0)
        report['lidar'] = {'precision': p, 'recall': r, 'detected': len(lidar_ep), 'truth': len(contact),
                           'matched_detected': md, 'matched_truth': mt,
                           'truth_episodes': [(round(a, 2), round(b, 2)) for a, b in contact],
                           'detected_episodes': [(round(a, 2), round(b, 2)) for a, b in lidar_ep]}

        # IMU vs blocked / flipped episodes.
        blocked = em.episodes([(t, abs(commanded(cmd, t)) >= 0.2 and abs(m.twist.linear.x) < 0.1)
                               for t, m in gt], merge_gap_s=0.5, min_len_s=0.3)
        flipped = em.episodes([(t, m.flipped) for t, m in gt], merge_gap_s=0.5)
        imu_truth = sorted(blocked + flipped)
        imu_ep = em.episodes([(t, m.collision) for t, m in imu_s], merge_gap_s=0.3)
        _, r, _, mt = em.match(imu_ep, imu_truth, before_s=0.5, after_s=1.0)
        # Precision: a detection during a true body contact is no false alarm even when the robot was not
        # commanded to move (a stop sent just before a wall: the detector fires only if the stop reaches
        # it after the impact, which depends on delivery order under load; neither outcome is wrong).
        p, _, md, _ = em.match(imu_ep, sorted(imu_truth + contact), before_s=0.5, after_s=1.0)
        report['imu'] = {'precision': p, 'recall': r, 'detected': len(imu_ep), 'truth': len(imu_truth),
                         'matched_detected': md, 'matched_truth': mt,
                         'kinds': sorted({int(m.kind) for _, m in imu_s if m.collision}),
                         'truth_episodes': [(round(a, 2), round(b, 2)) for a, b in imu_truth],
                         'detected_episodes': [(round(a, 2), round(b, 2)) for a, b in imu_ep]}

        # Bumpiness per message.
        tp = fp = fn = tn = 0
        for t, m in bump_s:
            window = [g for tg, g in gt if t - 1.0 <= tg <= t]
            if len(window) < 10:
                continue
            if len({g.terrain for g in window}) != 1 or any(g.in_contact for g in window):
                continue
            if min(abs(g.twist.linear.x) for g in window if g.header.stamp.to_sec() >= t - m.window_s) < 0.5:
                continue
            truth = window[-1].terrain == SimGroundTruth.TERRAIN_GRASS
            if m.bumpy and truth:
                tp += 1
            elif m.bumpy:
                fp += 1
            elif truth:
                fn += 1
            else:
                tn += 1
        report['bumpiness'] = {'precision': tp / (tp + fp) if tp + fp else 1.0,
                               'recall': tp / (tp + fn) if tp + fn else 1.0,
                               'tp': tp, 'fp': fp, 'fn': fn, 'tn': tn}
        report['relayed_scans'] = relayed[0]
        print('BAG_EVAL ' + json.dumps(report, sort_keys=True), flush=True)
        rospy.loginfo('BAG_EVAL %s', json.dumps(report, sort_keys=True))

        self.assertGreater(len(bump_s), 0, 'no events/bumpiness at all')
        for key, name in (('lidar_pr', 'lidar'), ('imu_pr', 'imu'), ('bump_pr', 'bumpiness')):
            if key in expect:
                res = report[name]
                if name != 'bumpiness':
                    self.assertGreater(res['truth'], 0, 'bag has no %s ground-truth episodes' % name)
                else:
                    self.assertGreater(tp + fn, 10, 'bag has too few bumpy samples')
                self.assertGreaterEqual(res['precision'], min_score, '%s precision: %s' % (name, res))
                self.assertGreaterEqual(res['recall'], min_score, '%s recall: %s' % (name, res))
        if 'lidar_fires' in expect:
            self.assertGreater(len(lidar_ep), 0, 'the LIDAR detector never fired')
        if 'lidar_silent' in expect:
            self.assertEqual(len(lidar_ep), 0, 'the LIDAR detector fired: %s' % lidar_ep)
        if 'imu_silent' in expect:
            self.assertEqual(len(imu_ep), 0, 'the IMU detector fired: %s' % imu_ep)
        if 'relay_scan' in expect:
            self.assertGreater(relayed[0], 0, 'the Jackal adapter relayed no scans onto scan')


if __name__ == '__main__':
    rostest.rosrun('badgr_drivers', 'bag_checker', BagTest)
