#!/usr/bin/env python3
"""End-to-end check of `roslaunch badgr collect.launch` in the small `wall` sim world.

Runs the launch file exactly as a user would (own master, rtf 3, a bounded duration) and checks that
* the launch ends by itself when the duration is reached (the collector is required) with every split
  closed (no .bag.active left);
* every split holds every expected topic (tf_static in each one), the first from sim time 0 (the detectors'
  events too), the next ones without a gap or an overlap in header stamps, at its expected rate;
* a collision is followed by a completed reset (back up, turn) and resumed random-walk driving;
* the commands are the collector's: reversing at backup_speed during the back-up, in the random-walk
  limits while driving.
The random-walk statistics themselves are checked with many samples by test_collector_random_walk.py.
"""
import shutil
import tempfile
import unittest

import rosbag
import rospy
import rostest
from badgr_msgs.msg import CollectorStatus as S

from collect_util import CollectLaunch, bags, split_index

DURATION_S = 45.0
RTF = 3.0
SPLIT_S = 20.0
# Expected rates [Hz of sim time]: the launch args below, the simulator's and detectors' defaults.
RATES = {
    "camera/image_raw": 10.0, "camera/camera_info": 10.0, "scan": 10.0, "imu/data": 100.0,
    "odometry/filtered": 50.0, "navsat/fix": 5.0, "compass/heading": 10.0, "cmd_vel": 20.0,
    "events/collision": 10.0,     # LIDAR detector: one per scan
    "events/bumpiness": 20.0,     # bumpiness labeller publish_rate_hz
    "tf": 50.0,                   # odom -> base_link at the odometry rate
    "sim/ground_truth/state": 50.0,
}
RATE_TOL = 0.2                    # +-20 %: the simulator may drop a few messages under load
# How far the recorder's receive times (its view of /clock) were seen to lag the sim on a loaded machine,
# around a split: only cmd_vel, without a header, is judged on them.
RECEIVE_LAG_S = 1.0
STATUS_HZ = (1.0, 4.0)            # 1 Hz plus one per state change


class TestCollectSim(unittest.TestCase):
    def test_collect_launch_in_the_wall_world(self):
        data_dir = tempfile.mkdtemp(prefix="collect_sim_bags_")
        # rtf 3, not 0: rates are checked, and on a loaded 2-core machine the Python collector's 20 Hz loop
        # (and the detectors) fall behind a simulator running flat out (README "Measured").
        run = CollectLaunch(data_dir, world="wall", seed=3, duration=DURATION_S, rtf=RTF, detector="lidar",
                            split_duration=SPLIT_S, camera_rate=10.0, lidar_rate=10.0, imu_rate=100.0,
                            odom_rate=50.0, control_rate=20.0, status_rate=1.0, output="screen")
        rc = run.wait(timeout_s=400.0)
        if rc is None:
            run.stop()
        out = run.output()
        self.assertIsNotNone(rc, "collect.launch did not end by itself:\n" + out[-3000:])
        run.stop()
        # The collector ended the launch: it reached its duration and, being required, took the rest down.
        self.assertIn("duration reached; exiting", out)
        self.assertIn("REQUIRED process [collector", out)
        closed, active = bags(data_dir)
        self.assertEqual(active, [], "open splits left after a clean shutdown")
        # 45 s (+ the shutdown) in 20 s splits: at least 3 splits (0..20, 20..40, 40..end).
        self.assertGreaterEqual(len(closed), 3, closed)
        closed.sort(key=split_index)
        self.assertEqual([split_index(b) for b in closed], list(range(len(closed))))

        # When the collector reached DONE: after it the launch shuts down, and the sim and the recorder
        # may outlive the collector by a few seconds of sim time (a trailing split without cmd_vel).
        t_done = None
        for path in closed:
            with rosbag.Bag(path) as bag:
                for _, msg, t in bag.read_messages(topics=["collector/status"]):
                    if msg.state == S.STATE_DONE and t_done is None:
                        t_done = t.to_sec()
        self.assertIsNotNone(t_done)
        status, cmds, collisions, odom = [], [], [], []
        # Per split and topic, the stamps of its messages: header stamps (sim time, as the simulator and the
        # detectors stamped them; what the dataset export uses), and for cmd_vel (no header) the recorder's
        # receive time. Receive times follow the recorder's view of /clock, which on a loaded machine lags
        # the sim by up to ~1 s around a split (seen: a split closed at 19.19 s of receive time held camera
        # frames stamped up to 20.1 s), so they do not show whether data is missing.
        splits = []
        for path in closed:
            with rosbag.Bag(path) as bag:
                info = bag.get_type_and_topic_info().topics
                start, end = bag.get_start_time(), bag.get_end_time()
                collector_topics = set() if start >= t_done else {"cmd_vel", "collector/status"}
                for topic in set(RATES) - {"cmd_vel"} | collector_topics | {"tf_static"}:
                    self.assertIn(topic, info, "%s missing in %s" % (topic, path))
                if end - start >= 0.9 * SPLIT_S and end <= t_done:
                    st_rate = info["collector/status"].message_count / (end - start)
                    self.assertTrue(STATUS_HZ[0] * 0.9 <= st_rate <= STATUS_HZ[1], st_rate)
                stamps = {topic: [] for topic in RATES}
                for topic, msg, t in bag.read_messages(topics=list(RATES) + ["collector/status"]):
                    ts = t.to_sec()   # receive time: the state machine's checks below use it throughout
                    if topic == "collector/status":
                        status.append((ts, msg))
                        continue
                    if topic == "cmd_vel":
                        cmds.append((ts, msg.linear.x, msg.angular.z))
                        stamps[topic].append(ts)
                        continue
                    if topic == "events/collision":
                        collisions.append((ts, msg.collision))
                    elif topic == "odometry/filtered":
                        odom.append((ts, msg.pose.pose.position.x, msg.pose.pose.position.y))
                    stamps[topic].append((msg.transforms[0] if topic == "tf" else msg).header.stamp.to_sec())
                # cmd_vel only while the collector ran (the sim and the recorder may outlive it)
                splits.append((path, end - start, end > t_done, stamps))

        # Every topic from the first moment: the simulator starts paused at sim time 0 until the recorder
        # and the detectors are connected to every publisher (collect.launch's start gate); the detectors
        # stamp their events with the IMU / scan stamps they come from, so theirs start at 0 too (a
        # detector that missed the first IMU messages starts late). Splits follow each other without a gap
        # or an overlap (a few periods of slack), and each full split holds every topic at its rate.
        for topic, hz in RATES.items():
            slack = 3.0 / hz + 0.3
            prev = None
            for path, span, after_done, stamps in splits:
                st = stamps[topic]
                collector_gone = topic == "cmd_vel" and after_done   # the collector ended in this split
                if collector_gone and not st:
                    break
                if prev is None:
                    self.assertLess(st[0], slack, "%s starts at %.2f s (%s)" % (topic, st[0], path))
                elif topic == "cmd_vel":   # receive times: the recorder may deliver a backlog late
                    self.assertTrue(0 <= st[0] - prev < slack + RECEIVE_LAG_S, "cmd_vel: %.2f s from its "
                                    "last receive time in a split to its first in %s" % (st[0] - prev, path))
                else:
                    self.assertTrue(0 < st[0] - prev < slack, "%s: %.2f s from its last stamp in a split to "
                                    "its first in %s" % (topic, st[0] - prev, path))
                if span >= 0.9 * SPLIT_S and not collector_gone:
                    rate = (len(st) - 1) / (st[-1] - st[0])
                    self.assertLess(abs(rate - hz), RATE_TOL * hz,
                                    "%s: %.1f Hz, expected %.1f Hz (%s)" % (topic, rate, hz, path))
                prev = st[-1]
                if collector_gone:
                    break
        # No command lost over the run: the collector's 20 Hz over all its splits (receive times over 45 s:
        # a lag of RECEIVE_LAG_S moves this by ~2 %).
        sent = [t for _, _, after_done, stamps in splits if not after_done for t in stamps["cmd_vel"]]
        rate = (len(sent) - 1) / (sent[-1] - sent[0])
        self.assertLess(abs(rate - RATES["cmd_vel"]), 0.05 * RATES["cmd_vel"], "cmd_vel: %.2f Hz" % rate)
        print("first event stamps: %s" % ", ".join("%s %.2f s" % (t, splits[0][3][t][0])
                                                   for t in RATES if t.startswith("events/")))

        # Collision -> BACKING_UP -> TURNING -> DRIVING, in this order.
        states = [(t, m.state) for t, m in status]
        t_back = next(t for t, s in states if s == S.STATE_BACKING_UP)
        t_turn = next(t for t, s in states if s == S.STATE_TURNING and t > t_back)
        t_drive = next(t for t, s in states if s == S.STATE_DRIVING and t > t_turn)
        # The detector reported the collision just before the back-up began (status at the next 10 Hz tick).
        self.assertTrue(any(c and t_back - 1.0 <= t <= t_back for t, c in collisions))
        # Back-up: reversing at backup_speed_mps (0.5), straight.
        back = [(v, w) for t, v, w in cmds if t_back + 0.15 < t < t_turn - 0.15]
        self.assertTrue(back and all(v == -0.5 and w == 0.0 for v, w in back), back)
        turn = [(v, w) for t, v, w in cmds if t_turn + 0.15 < t < t_drive - 0.15]
        self.assertTrue(turn and all(v == 0.0 and abs(w) == 1.0 for v, w in turn), turn)
        # Resumed driving: random-walk commands within the limits and the robot moves again.
        t_next = next((t for t, s in states if t > t_drive and s != S.STATE_DRIVING), t_drive + 5.0)
        drive = [(v, w) for t, v, w in cmds if t_drive + 0.15 < t < t_next - 0.15]
        self.assertTrue(drive and all(0.75 <= v <= 1.25 and -1.0 <= w <= 1.0 for v, w in drive), drive)
        # Each random-walk command is held dt_s = 0.25 s: the gaps between command changes are whole
        # multiples of 0.25 s. Receive stamps in the bag jitter (on a loaded machine the control tick can
        # be late by a few 10 ms of sim time), so the test is on the median: a 10 Hz loop, which
        # can only hold 0.2 or 0.3 s, would be 0.05 s off on every gap.
        all_drive = []
        for (ta, sa), (tb, _) in zip(states, states[1:] + [(float("inf"), None)]):
            if sa == S.STATE_DRIVING:
                all_drive.append([(t, v, w) for t, v, w in cmds if ta + 0.15 < t < tb - 0.15])
        gaps = []
        for seg in all_drive:
            ch = [t for (t, v, w), (_, v0, w0) in zip(seg[1:], seg) if (v, w) != (v0, w0)]
            gaps += [b - a for a, b in zip(ch, ch[1:])]
        self.assertGreater(len(gaps), 20)
        off = sorted(abs(g / 0.25 - round(g / 0.25)) * 0.25 for g in gaps)
        self.assertLess(off[len(off) // 2], 0.025, sorted(gaps)[:10])
        self.assertAlmostEqual(sorted(gaps)[len(gaps) // 2], 0.25, delta=0.025)
        p = [(x, y) for t, x, y in odom if t_drive <= t <= t_next]
        moved = sum(((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5 for a, b in zip(p, p[1:]))
        # At >= 0.75 m/s, allowing 1 s to accelerate; at least 0.2 m even for a short drive.
        self.assertGreater(moved, max(0.2, 0.75 * (t_next - t_drive - 1.0) * 0.8), (moved, t_drive, t_next))
        last = status[-1][1]
        self.assertEqual(last.state, S.STATE_DONE)
        self.assertGreaterEqual(last.collisions, 1)
        self.assertGreaterEqual(last.resets, 1)
        self.assertEqual(last.flips, 0)
        self.assertGreater(last.distance_m, 3.0)
        rospy.loginfo("collect_sim: %d splits, %d collisions, %d resets, %.1f m in %.0f s",
                      len(closed), last.collisions, last.resets, last.distance_m, last.time_collected_s)
        shutil.rmtree(data_dir, ignore_errors=True)
        shutil.rmtree(run.ros_home, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("collect_sim_check")
    rostest.rosrun("badgr", "collect_sim", TestCollectSim)
