#!/usr/bin/env python3
"""Fault test of collection: `kill -9` the recorder in the middle of a collect.launch run.

Expected (README "Collection", recovering bags): every closed split opens as it is; the open split is
left as <name>.bag.active without an index, `rosbag reindex` restores it (every chunk written before
the kill), and nothing already written was touched. The rest of the launch keeps running (the recorder
is not required) until it is stopped with Ctrl-C (SIGINT).
"""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest

from collect_util import CollectLaunch, bags, split_index, wait_for

SPLIT_S = 15.0
RTF = 3.0   # a capped simulator: at rtf 0 on a loaded 2-core machine splits go by in a fraction of a second


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie until roslaunch reaps it: read its state.
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


class TestCollectFault(unittest.TestCase):
    def test_kill_recorder_then_reindex(self):
        data_dir = tempfile.mkdtemp(prefix="collect_fault_bags_")
        run = CollectLaunch(data_dir, world="wall", seed=5, duration=0, rtf=RTF, split_duration=SPLIT_S,
                            output="screen")
        try:
            # Two closed splits and an open one holding at least one chunk (768 KB) of data. The
            # simulator is paused for the kill, so the recorder cannot move on to a new split meanwhile.
            def ready():
                closed, active = bags(data_dir)
                return len(closed) >= 2 and len(active) == 1 and os.path.getsize(active[0]) > 768 * 1024
            for _ in range(20):
                wait_for(ready, 300.0, what="two closed splits and a filled open one")
                run.call("/sim/pause", "true")
                time.sleep(0.5)                       # messages in flight reach the recorder
                if ready():
                    break
                run.call("/sim/pause", "false")
            closed_before, (active,) = bags(data_dir)
            sizes = {p: os.path.getsize(p) for p in closed_before}
            mtimes = {p: os.stat(p).st_mtime_ns for p in closed_before}
            pid = wait_for(lambda: run.node_pid("/recorder"), 30.0, what="recorder pid")
            os.kill(pid, signal.SIGKILL)
            wait_for(lambda: not alive(pid), 30.0, what="recorder gone")
            # The collector keeps driving without the recorder; the launch still runs.
            run.call("/sim/pause", "false")
            time.sleep(1.0)
            self.assertIsNone(run.proc.poll(), "collect.launch ended when the recorder died")
        finally:
            rc = run.stop()
        self.assertEqual(rc, 0, run.output()[-3000:])

        closed, actives = bags(data_dir)
        # Nothing was written after the kill, and nothing already written changed.
        self.assertEqual(actives, [active])
        self.assertEqual(closed, closed_before)
        for p in closed:
            self.assertEqual(os.path.getsize(p), sizes[p])
            self.assertEqual(os.stat(p).st_mtime_ns, mtimes[p])
        # Split indices 0..N-1 closed, N open.
        self.assertEqual(sorted(split_index(p) for p in closed), list(range(len(closed))))
        self.assertEqual(split_index(active), len(closed))

        # Every closed split opens as it is and holds images.
        end_prev = 0.0
        for p in sorted(closed, key=split_index):
            with rosbag.Bag(p) as b:
                info = b.get_type_and_topic_info().topics
                # A real split of data (10 Hz camera; more than half kept even on a loaded machine).
                self.assertGreater(info["camera/image_raw"].message_count, 0.5 * 10 * SPLIT_S)
                end_prev = b.get_end_time()
        # The open split has no index ...
        with self.assertRaises(rosbag.ROSBagUnindexedException):
            rosbag.Bag(active)
        # ... and `rosbag reindex` restores it (leaving the original as <name>.bag.orig.active).
        out = subprocess.run(["rosbag", "reindex", active], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=300)
        self.assertEqual(out.returncode, 0, out.stdout)
        self.assertTrue(os.path.exists(active.replace(".bag.active", ".bag.orig.active")))
        recovered = active[:-len(".active")]
        os.rename(active, recovered)
        with rosbag.Bag(recovered) as b:
            info = b.get_type_and_topic_info().topics
            # At least the chunk that was on disk before the kill: more than a second of images at 10 Hz.
            self.assertGreater(info["camera/image_raw"].message_count, 10)
            self.assertIn("tf_static", info)           # latched topics repeated in every split
            self.assertGreaterEqual(b.get_start_time(), end_prev - 0.5)
            n = sum(1 for _ in b.read_messages())
            self.assertEqual(n, b.get_message_count())
        rospy.loginfo("collect_fault: %d closed splits, recovered %d messages from the killed split",
                      len(closed), n)
        shutil.rmtree(data_dir, ignore_errors=True)
        shutil.rmtree(run.ros_home, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("collect_fault_check")
    rostest.rosrun("badgr", "collect_fault", TestCollectFault)
