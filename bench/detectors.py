#!/usr/bin/env python3
"""Benchmark of the badgr_drivers event detectors.

1. Core throughput: runs the package's C++ `detectors_bench` (ROS-free cores: 360-beam scans through the
   LIDAR detector, cached beam geometry and the straightforward reference in interleaved rounds; 100 Hz IMU
   samples through the IMU collision detector and the bumpiness labeller).
2. End-to-end latency through one nodelet manager: starts a private roscore, a manager with the three
   detector nodelets and the C++ `badgr_drivers/LatencyProbe` nodelet, which publishes stamped scans
   (10 Hz) and IMU samples (100 Hz) with commands and odometry as shared pointers and measures receive
   time minus header stamp of events/collision and events/bumpiness (all C++ in one process, no
   serialisation, wall clock). The manager runs at real-time priority (SCHED_FIFO 10, as a robot runs
   its driver manager) where the user may (`chrt`), else at normal priority (key latency_sched).
   Then the same at normal priority (keys *_fair): on a loaded machine the difference is the scheduler's.
   wakeup_late_ms_p99*: how late the probe's publishing thread woke (the machine's jitter, same priority).
3. With --python-path, also the same stream from a Python publisher to a Python subscriber through a
   normal-priority manager (serialised over TCP both ways): keys *_python.

Needs a built workspace (source devel/setup.bash). Prints one JSON object as its last line.
  python bench/detectors.py [--seconds 15] [--scans 200000] [--imu 2000000] [--sched fifo|other]
                            [--python-path]
"""
import argparse
import json
import math
import os
import random
import signal
import subprocess
import sys
import tempfile
import threading
import time


def core_bench(scans, imu):
    from catkin.find_in_workspaces import find_in_workspaces
    exe = find_in_workspaces(search_dirs=['libexec'], project='badgr_drivers', path='detectors_bench',
                             first_match_only=True)
    if not exe:
        sys.exit('detectors_bench not found: build the workspace and source devel/setup.bash')
    out = subprocess.run([exe[0], str(scans), str(imu)], check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def percentile(xs, p):
    xs = sorted(xs)
    if not xs:
        return float('nan')
    k = (len(xs) - 1) * p / 100.0
    lo, hi = int(math.floor(k)), int(math.ceil(k))
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


class Graph:
    """A private roscore and a nodelet manager with the three detectors (LIDAR and IMU collision remapped to
    lidar/events/collision and imu/events/collision)."""

    def __init__(self, prefix=()):
        self.prefix = list(prefix)  # for the manager, e.g. chrt -f 10
        from badgr_msgs.ports import free_port, own_master_env
        self.port = free_port()
        # scripts/bench sets ROS_HOME; run alone, the logs go to a fresh temporary directory
        ros_home = os.environ.get('ROS_HOME') or tempfile.mkdtemp(prefix='badgr-bench-')
        self.env = own_master_env(self.port, ros_home)
        self.procs = []

    def start(self, cmd):
        p = subprocess.Popen(cmd, env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
        self.procs.append(p)
        return p

    def __enter__(self):
        try:
            self.start(['roscore', '-p', str(self.port)])
            os.environ['ROS_MASTER_URI'] = self.env['ROS_MASTER_URI']
            import rosgraph
            deadline = time.monotonic() + 30
            while not rosgraph.is_master_online():
                if time.monotonic() > deadline:
                    sys.exit('roscore did not start')
                time.sleep(0.1)
            self.start(self.prefix + ['rosrun', 'nodelet', 'nodelet', 'manager', '__name:=bench_manager'])
            for name, typ in (('lidar', 'LidarCollisionDetector'), ('imu', 'ImuCollisionDetector'),
                              ('bump', 'BumpinessLabeller')):
                remap = ['events/collision:=%s/events/collision' % name] if name != 'bump' else []
                self.start(['rosrun', 'nodelet', 'nodelet', 'load', 'badgr_drivers/' + typ, 'bench_manager',
                            '__name:=' + name] + remap)
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def __exit__(self, *exc):
        for p in reversed(self.procs):
            try:
                os.killpg(p.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
        for p in reversed(self.procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def probe_latency(graph, seconds, warmup=2.0):
    """The C++ LatencyProbe nodelet in the detectors' manager; returns its latency lists [ms]."""
    with tempfile.TemporaryDirectory(prefix='badgr_bench_') as tmp:
        out = os.path.join(tmp, 'latency.json')
        loader = graph.start(['rosrun', 'nodelet', 'nodelet', 'load', 'badgr_drivers/LatencyProbe',
                              'bench_manager', '__name:=latency_probe', '_output:=' + out,
                              '_seconds:=%g' % seconds, '_warmup_s:=%g' % warmup])
        # Connecting takes seconds at most, draining a few; the probe writes an error file itself on both.
        deadline = time.monotonic() + warmup + seconds + 60
        while not os.path.exists(out):
            if time.monotonic() > deadline:
                sys.exit('the latency probe wrote no result')
            if loader.poll() is not None:
                sys.exit('loading badgr_drivers/LatencyProbe failed (exit %s)' % loader.returncode)
            time.sleep(0.2)
        with open(out) as f:
            result = json.load(f)
        # The loader unloads the probe when interrupted: its publishers stop before the next measurement.
        os.killpg(loader.pid, signal.SIGINT)
        loader.wait(timeout=10)
    if 'error' in result:
        sys.exit('latency probe: ' + result['error'])
    return result


def python_latency(seconds):
    """Python publisher and subscriber through the same manager (serialised both ways)."""
    import rospy
    from badgr_msgs.msg import Bumpiness, Collision
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import Imu, LaserScan
    rospy.init_node('detectors_bench', disable_signals=True)
    lat = {'lidar': [], 'imu': [], 'bumpiness': []}
    lock = threading.Lock()
    measuring = [False]

    def cb(key):
        def f(m):
            now = rospy.Time.now()
            if measuring[0]:
                with lock:
                    lat[key].append((now - m.header.stamp).to_sec() * 1000.0)
        return f
    subs = [rospy.Subscriber(topic, typ, cb(key), queue_size=100, tcp_nodelay=True)
            for topic, typ, key in (('lidar/events/collision', Collision, 'lidar'),
                                    ('imu/events/collision', Collision, 'imu'),
                                    ('events/bumpiness', Bumpiness, 'bumpiness'))]
    scan_pub = rospy.Publisher('scan', LaserScan, queue_size=10, tcp_nodelay=True)
    imu_pub = rospy.Publisher('imu/data', Imu, queue_size=100, tcp_nodelay=True)
    cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
    odom_pub = rospy.Publisher('odometry/filtered', Odometry, queue_size=10)
    deadline = time.monotonic() + 30
    while (scan_pub.get_num_connections() == 0 or imu_pub.get_num_connections() == 0 or
           cmd_pub.get_num_connections() == 0):
        if time.monotonic() > deadline:
            sys.exit('the nodelets did not subscribe')
        time.sleep(0.05)
    scan = LaserScan()
    scan.header.frame_id = 'laser'
    scan.angle_min, scan.angle_increment = -math.pi, 2 * math.pi / 360
    scan.angle_max = scan.angle_min + 359 * scan.angle_increment
    scan.range_min, scan.range_max = 0.1, 12.0
    rng = random.Random(3)
    scan.ranges = [rng.uniform(0.5, 11.0) for _ in range(360)]
    imu = Imu()
    imu.header.frame_id = 'imu_link'
    imu.linear_acceleration.z = 9.81
    warmup = 2.0
    t0 = time.monotonic()
    k = 0
    while time.monotonic() - t0 < warmup + seconds:
        measuring[0] = time.monotonic() - t0 >= warmup
        stamp = rospy.Time.now()
        imu.header.stamp = stamp
        imu.angular_velocity.x = 0.2 * (1 if k % 2 else -1)
        imu_pub.publish(imu)
        if k % 10 == 0:
            scan.header.stamp = stamp
            scan_pub.publish(scan)
            t = Twist()
            t.linear.x = 1.0
            cmd_pub.publish(t)
            o = Odometry()
            o.header.stamp = stamp
            o.twist.twist.linear.x = 1.0
            odom_pub.publish(o)
        k += 1
        # 100 Hz on the wall clock
        time.sleep(max(0.0, t0 + k * 0.01 - time.monotonic()))
    measuring[0] = False
    time.sleep(0.2)
    for p in (scan_pub, imu_pub, cmd_pub, odom_pub):
        p.unregister()
    for sub in subs:
        sub.unregister()
    with lock:
        return {key: list(v) for key, v in lat.items()}


FIFO = ['chrt', '-f', '10']


def fifo_allowed():
    try:
        done = subprocess.run(FIFO + ['true'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return False
    return done.returncode == 0


def stats(lat, suffix=''):
    all_ms = lat['lidar'] + lat['imu'] + lat['bumpiness']
    result = {
        'latency_ms_p50' + suffix: round(percentile(all_ms, 50), 3),
        'latency_ms_p99' + suffix: round(percentile(all_ms, 99), 3),
        'latency_samples' + suffix: len(all_ms),
    }
    for key in ('lidar', 'imu', 'bumpiness'):
        v = lat[key]
        result['latency_ms_p50_' + key + suffix] = round(percentile(v, 50), 3)
        result['latency_ms_p99_' + key + suffix] = round(percentile(v, 99), 3)
        result['latency_samples_' + key + suffix] = len(v)
    if 'wakeup_late' in lat:
        result['wakeup_late_ms_p99' + suffix] = round(percentile(lat['wakeup_late'], 99), 3)
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--seconds', type=float, default=15.0, help='latency measurement duration [s]')
    ap.add_argument('--scans', type=int, default=200000, help='scans for the core throughput run')
    ap.add_argument('--imu', type=int, default=2000000, help='IMU samples for the core throughput run')
    ap.add_argument('--sched', choices=('fifo', 'other'), default='fifo',
                    help="the manager's policy for the headline latency (fifo: other if refused)")
    ap.add_argument('--python-path', action='store_true',
                    help='also measure a Python publisher and subscriber through the same manager')
    args = ap.parse_args()
    core = core_bench(args.scans, args.imu)
    fifo = args.sched == 'fifo' and fifo_allowed()
    if args.sched == 'fifo' and not fifo:
        print('chrt -f refused: measuring at normal priority', file=sys.stderr)
    lat_fair = lat_py = None
    with Graph(FIFO if fifo else ()) as graph:
        lat = probe_latency(graph, args.seconds)
    if fifo or args.python_path:
        with Graph() as graph:
            if fifo:
                lat_fair = probe_latency(graph, args.seconds)
            if args.python_path:
                lat_py = python_latency(args.seconds)
    result = {
        'lidar_scans_per_s': core['lidar_scans_per_s'],
        'lidar_reference_scans_per_s': core['lidar_reference_scans_per_s'],
        'lidar_speedup': core['lidar_speedup'],
        'imu_msgs_per_s': core['imu_msgs_per_s'],
        'bumpiness_msgs_per_s': core['bumpiness_msgs_per_s'],
    }
    result['latency_sched'] = 'SCHED_FIFO 10' if fifo else 'SCHED_OTHER'
    result.update(stats(lat))
    if lat_fair is not None:
        result.update(stats(lat_fair, '_fair'))
    if lat_py is not None:
        result.update(stats(lat_py, '_python'))
    result['load_average_1min'] = round(os.getloadavg()[0], 2)
    print(json.dumps(result))


if __name__ == '__main__':
    main()
