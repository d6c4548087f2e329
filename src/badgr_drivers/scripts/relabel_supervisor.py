#!/usr/bin/env python3
"""relabel.launch's supervisor: replays a bag through fresh detectors and records the result, honestly.

It checks the bag before anything runs (missing, empty, unindexed or truncated: an error, exit 1), starts
the recorder and the player itself (the player paused until the recorder and the detectors are connected,
so nothing of the bag's start is lost), warns when a detector's input is not in the bag or has no
publisher a few seconds into playback, waits for the player and fails when it fails, waits for the last
fresh events, stops the recorder with SIGINT so the output bag is closed and indexed, and checks it.
A detector that refused to label (IMU gravity check) or produced no events at all is an error too, and so is
an output that lost messages of a replayed topic (a machine too busy for the playback rate: the recorder
drops what it cannot take, and the export would then break episodes at the gaps).

roslaunch 1.15 exits 0 whenever a required node ends, whatever its status; the status is also written to
~status_file, which `rosrun badgr_drivers relabel` turns into its exit status.
"""
import os
import signal
import subprocess
import sys
import threading
import time
import xmlrpc.client

import rosbag
import rosgraph
import rospy
from badgr_msgs.msg import Bumpiness, Collision
from rosgraph_msgs.msg import Log

EXCLUDE = '(/old_events/.*)|(/rosout.*)|(/clock)|(.*/bond)'
# Input parameters of each detector (the robot profile's topics/*) and the message type each one takes.
INPUTS = {
    'lidar_collision_detector': [('topics/scan', 'scan', 'sensor_msgs/LaserScan')],
    'imu_collision_detector': [('topics/imu', 'imu/data', 'sensor_msgs/Imu'),
                               ('topics/odometry', 'odometry/filtered', 'nav_msgs/Odometry'),
                               ('topics/cmd_executed', 'cmd_vel', 'geometry_msgs/Twist')],
    'bumpiness_labeller': [('topics/imu', 'imu/data', 'sensor_msgs/Imu')],
}
ARG_OF = {'topics/scan': 'scan_topic', 'topics/imu': 'imu_topic', 'topics/odometry': 'odom_topic',
          'topics/cmd_executed': 'cmd_topic'}


def check_bag(path):
    """{topic: (type, count)} and (start, end) of a bag; raises ValueError with a one-line reason."""
    name = os.path.basename(path)
    if not path:
        raise ValueError('no bag given: bag:=/path/to/run.bag')
    if not os.path.isfile(path):
        raise ValueError('%s: no such bag file' % path)
    try:
        with rosbag.Bag(path) as bag:
            info = bag.get_type_and_topic_info().topics
            topics = {'/' + t.lstrip('/'): (v.msg_type, v.message_count) for t, v in info.items()}
            if not sum(c for _, c in topics.values()):
                raise ValueError('%s: the bag holds no messages' % name)
            return topics, (bag.get_start_time(), bag.get_end_time())
    except rosbag.ROSBagUnindexedException:
        raise ValueError('%s: the bag is unindexed (recording interrupted or truncated): '
                         'run `rosbag reindex %s` first' % (name, name))
    except rosbag.ROSBagException as e:
        raise ValueError('%s: cannot read the bag (truncated or corrupt?): %s' % (name, e))


def lost_messages(in_topics, out_counts):
    """[(topic, recorded, in the bag)] for every replayed topic whose recording holds fewer messages than the
    input bag. in_topics: check_bag's {'/topic': (type, count)}; out_counts: {'/topic' or 'topic': count}. The
    old events/* (replayed as old_events/*, not recorded) and the topics the recorder excludes are skipped."""
    import re
    out = {'/' + t.lstrip('/'): n for t, n in out_counts.items()}
    lost = []
    for topic, (_, n) in sorted(in_topics.items()):
        if topic in ('/events/collision', '/events/bumpiness') or re.fullmatch(EXCLUDE, topic):
            continue
        if out.get(topic, 0) < n:
            lost.append((topic, out.get(topic, 0), n))
    return lost


class Supervisor:
    def __init__(self):
        self.bag = rospy.get_param('~bag', '')
        self.out = rospy.get_param('~out', 'relabelled.bag')
        self.out_path = self.out if os.path.isabs(self.out) else os.path.join(os.getcwd(), self.out)
        self.compression = rospy.get_param('~compression', '--lz4')
        self.rate = float(rospy.get_param('~rate', 1.0))
        self.no_pub_s = float(rospy.get_param('~no_publisher_timeout_s', 5.0))
        self.status_file = rospy.get_param('~status_file', '')
        self.nodes = [n for n in rospy.get_param('~detectors', '').split() if n]
        self.master = rosgraph.Master(rospy.get_name())
        self.errors, self.warnings = [], []
        self.lock = threading.Lock()
        self.counts = {'events/collision': 0, 'events/bumpiness': 0}
        self.collisions = 0
        self.last_event_wall = None
        self.refusals = []
        self.procs = []
        self.in_topics = {}

    # --- helpers -----------------------------------------------------------------------------------
    def warn(self, text):
        self.warnings.append(text)
        rospy.logwarn('relabel: %s', text)

    def _on_collision(self, m):
        with self.lock:
            self.counts['events/collision'] += 1
            self.collisions += int(m.collision)
            self.last_event_wall = time.monotonic()

    def _on_bumpiness(self, _):
        with self.lock:
            self.counts['events/bumpiness'] += 1
            self.last_event_wall = time.monotonic()

    def _on_log(self, m):
        # The detectors' own errors (a nodelet logs under its manager's name): refusals, bad parameters.
        names = [n.strip('/') for n in self.nodes + ['detector_manager']]
        if m.level >= Log.ERROR and (m.name.strip('/') in names or 'refusing to label' in m.msg):
            with self.lock:
                self.refusals.append('%s: %s' % (m.name, m.msg))

    def _state(self):
        pubs, subs, _ = self.master.getSystemState()
        return {t: set(n) for t, n in pubs}, {t: set(n) for t, n in subs}

    def _wait(self, cond, timeout_s, what):
        """Wait (wall clock) until cond() holds; False and a warning after timeout_s."""
        end = time.monotonic() + timeout_s
        while not rospy.is_shutdown():
            if cond():
                return True
            if time.monotonic() > end:
                self.warn('%s: not after %.0f s; going on' % (what, timeout_s))
                return False
            time.sleep(0.05)
        return False

    def inputs(self):
        """{resolved topic: [(detector, param, type)]} of the detectors that run."""
        out = {}
        for node in self.nodes:
            base = node.strip('/')
            for param, default, typ in INPUTS.get(base.split('/')[-1], []):
                name = rospy.get_param('/%s/%s' % (base, param), default)
                ns = '/' + '/'.join(base.split('/')[:-1])
                topic = rosgraph.names.resolve_name(name, ns if ns != '/' else '/')
                out.setdefault(topic, []).append((base.split('/')[-1], param, typ))
        return out

    # --- the run -----------------------------------------------------------------------------------
    def run(self):
        try:
            topics, (t0, t1) = check_bag(self.bag)
        except ValueError as e:
            return self.finish(str(e))
        rospy.loginfo('relabel: %s: %d topics, %.1f s of record time', os.path.basename(self.bag),
                      len(topics), t1 - t0)
        self.in_topics = topics
        inputs = self.inputs()
        for topic, users in sorted(inputs.items()):
            if topic in topics:
                continue
            typ = users[0][2]
            same = sorted(t for t, (ty, _) in topics.items() if ty == typ)
            self.warn('%s reads %s, which is not in the bag (%s topics in the bag: %s): pass %s:=<topic>'
                      % (', '.join(u[0] for u in users), topic, typ, ', '.join(same) or 'none',
                         ARG_OF.get(users[0][1], users[0][1])))
        rospy.Subscriber('/rosout_agg', Log, self._on_log, queue_size=200)
        rospy.Subscriber('events/collision', Collision, self._on_collision, queue_size=1000)
        rospy.Subscriber('events/bumpiness', Bumpiness, self._on_bumpiness, queue_size=1000)

        rec_cmd = ['rosbag', 'record'] + ([self.compression] if self.compression else []) + [
            '-O', self.out, '-a', '-x', EXCLUDE, '__name:=relabel_recorder']
        play_cmd = ['rosbag', 'play', '--clock', '--pause', '--quiet', '--queue=10000', '-r', str(self.rate),
                    self.bag, 'events/collision:=old_events/collision',
                    'events/bumpiness:=old_events/bumpiness', '__name:=relabel_player']
        recorder = subprocess.Popen(rec_cmd)
        self.procs.append(recorder)
        player = subprocess.Popen(play_cmd, stdin=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self.procs.append(player)
        stderr_lines = []
        threading.Thread(target=lambda: stderr_lines.extend(player.stderr), daemon=True).start()

        # Unpause once the recorder hears every replayed topic and the detectors hear their inputs.
        recorder_node = '/relabel_recorder'
        player_node = '/relabel_player'

        def connected():
            """The player has a live connection to the recorder on every topic it plays, and to a
            detector on every detector input it plays (a subscriber registered at the master is not yet
            connected: un-pausing then would lose the first messages)."""
            if player.poll() is not None:
                return True
            pubs, subs = self._state()
            played = [t for t, n in pubs.items() if player_node in n and not t.startswith('/old_events')
                      and t not in ('/clock', '/rosout')]
            if not played:
                return False
            try:
                _, _, info = xmlrpc.client.ServerProxy(self.master.lookupNode(player_node)).getBusInfo(
                    rospy.get_name())
            except Exception:
                return False
            links = {}
            for c in info:  # [id, peer caller id, direction, transport, topic, (connected), ...]
                if len(c) > 4 and c[2] == 'o' and (len(c) < 6 or c[5]):
                    links.setdefault(c[4], set()).add(c[1].rstrip('/'))
            rec_ok = all(recorder_node in links.get(t, ()) for t in played)
            me = {recorder_node, rospy.get_name()}
            det_ok = all(links.get(t, set()) - me for t in inputs if t in played)
            return rec_ok and det_ok
        self._wait(connected, 30.0, 'recorder and detectors connected to the player')
        if player.poll() is None:
            try:
                svc = [s for s in self._services() if s.endswith('/pause_playback') and player_node in s]
                if not svc:
                    raise RuntimeError('no pause_playback service of %s' % player_node)
                from std_srvs.srv import SetBool
                rospy.wait_for_service(svc[0], timeout=10.0)
                rospy.ServiceProxy(svc[0], SetBool)(False)
            except Exception as e:  # an old player: it would stay paused; stop with an error
                self.stop(player)
                self.stop(recorder)
                return self.finish('cannot start playback: %s' % e)

        # No-publisher check a few seconds into playback.
        deadline = time.monotonic() + self.no_pub_s
        warned = False
        while player.poll() is None and not rospy.is_shutdown():
            if not warned and time.monotonic() > deadline:
                warned = True
                pubs, _ = self._state()
                for topic, users in sorted(inputs.items()):
                    if not pubs.get(topic):
                        self.warn('no publisher on %s after %.0f s of playback: %s label nothing from it'
                                  % (topic, self.no_pub_s, ', '.join(sorted({u[0] for u in users}))))
            time.sleep(0.05)
        rc = player.wait()
        if rc != 0:
            self.stop(recorder)
            tail = ''.join(stderr_lines[-5:]).strip()
            return self.finish('playback of %s failed (rosbag play exit status %d)%s'
                               % (os.path.basename(self.bag), rc, (': ' + tail) if tail else ''))
        # The detectors' last events: wait until none has arrived for 1 s (at most 15 s).
        self._wait(lambda: self.last_event_wall is None or time.monotonic() - self.last_event_wall > 1.0,
                   15.0, 'the detectors to go quiet')
        self.stop(recorder)
        # `rosbag record` (a Python wrapper) can exit on SIGINT before its recorder process has indexed the
        # bag and renamed OUT.active to OUT: wait for the file (a loaded machine made the read race it).
        out = self.out_path
        self._wait(lambda: os.path.exists(out) and not os.path.exists(out + '.active'), 30.0,
                   'the recorder to close %s' % out)
        return self.finish(None)

    def _services(self):
        _, _, srvs = self.master.getSystemState()
        return [s for s, _ in srvs]

    def stop(self, proc):
        """SIGINT (rosbag closes and indexes its bag), then wait; SIGKILL only after 30 s."""
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(30.0)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()

    def finish(self, error):
        if error:
            self.errors.append(error)
        with self.lock:
            refusals = list(self.refusals)
            counts = dict(self.counts)
        for r in refusals:
            self.errors.append('detector refused: %s' % r)
        if not error:
            for topic, n in counts.items():
                if n == 0:
                    self.errors.append('no fresh %s at all: see the warnings above' % topic)
            out = self.out_path
            try:
                with rosbag.Bag(out) as b:
                    info = b.get_type_and_topic_info().topics
                got = {t.lstrip('/'): v.message_count for t, v in info.items()}
                rospy.loginfo('relabel: wrote %s: %d events/collision (%d collision), %d events/bumpiness, '
                              '%d topics', out, got.get('events/collision', 0), self.collisions,
                              got.get('events/bumpiness', 0), len(got))
                lost = lost_messages(self.in_topics, got)
                if lost:
                    self.errors.append(
                        'the output lost messages of %d replayed topic(s): %s; the machine could not keep up '
                        'with rate %g: relabel again at a lower rate' % (len(lost), ', '.join(
                            '%s %d of %d' % (t, g, n) for t, g, n in lost), self.rate))
            except Exception as e:
                self.errors.append('output bag %s is not readable (%s: %s)' % (out, type(e).__name__, e))
        status = 1 if self.errors else 0
        for e in self.errors:
            rospy.logerr('relabel: %s', e)
        # Also on stderr: rosconsole may lose lines at exit.
        for e in self.errors:
            print('relabel: error: %s' % e, file=sys.stderr)
        if self.status_file:
            with open(self.status_file, 'w') as f:
                f.write('%d\n' % status)
                for e in self.errors:
                    f.write('error: %s\n' % e)
                for w in self.warnings:
                    f.write('warning: %s\n' % w)
        return status


def main():
    rospy.init_node('relabel', disable_signals=False)
    sup = Supervisor()
    try:
        status = sup.run()
    finally:
        for p in sup.procs:
            sup.stop(p)
    sys.exit(status)


if __name__ == '__main__':
    main()
