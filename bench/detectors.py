#!/usr/bin/env python3
"""Benchmark of the badgr_drivers event detectors.

1. Core throughput: runs the package's C++ `detectors_bench` (ROS-free cores: 360-beam scans through the
   LIDAR detector, 100 Hz IMU samples through the IMU collision detector and the bumpiness labeller).
2. End-to-end latency through one nodelet manager: starts a private roscore, a manager with the three
   nodelets, publishes stamped scans (10 Hz) and IMU samples (100 Hz) with commands and odometry, and
   measures receive time minus header stamp of events/collision and events/bumpiness (Python publisher
   and subscriber included, wall clock).

Needs a built workspace (source devel/setup.bash). Prints one JSON object as its last line.
  python bench/detectors.py [--seconds 15] [--scans 200000] [--imu 2000000]
"""
import argparse
import json
import math
import os
import random
import signal
import subprocess
import sys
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


def latency_bench(seconds):
    port = random.randint(11400, 11999)
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    env.setdefault('ROS_HOME', os.path.join('/tmp', 'badgr_bench_ros_home'))
    procs = []

    def start(cmd):
        procs.append(subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                      start_new_session=True))
    try:
        start(['roscore', '-p', str(port)])
        os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
        import rosgraph
        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online():
            if time.monotonic() > deadline:
                sys.exit('roscore did not start')
            time.sleep(0.1)
        start(['rosrun', 'nodelet', 'nodelet', 'manager', '__name:=bench_manager'])
        for name, typ in (('lidar', 'LidarCollisionDetector'), ('imu', 'ImuCollisionDetector'),
                          ('bump', 'BumpinessLabeller')):
            remap = ['events/collision:=%s/events/collision' % name] if name != 'bump' else []
            start(['rosrun', 'nodelet', 'nodelet', 'load', 'badgr_drivers/' + typ, 'bench_manager',
                   '__name:=' + name] + remap)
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
        rospy.Subscriber('lidar/events/collision', Collision, cb('lidar'), queue_size=100, tcp_nodelay=True)
        rospy.Subscriber('imu/events/collision', Collision, cb('imu'), queue_size=100, tcp_nodelay=True)
        rospy.Subscriber('events/bumpiness', Bumpiness, cb('bumpiness'), queue_size=100, tcp_nodelay=True)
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
        with lock:
            return {key: list(v) for key, v in lat.items()}
    finally:
        for p in reversed(procs):
            try:
                os.killpg(p.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
        for p in reversed(procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--seconds', type=float, default=15.0, help='latency measurement duration [s]')
    ap.add_argument('--scans', type=int, default=200000, help='scans for the core throughput run')
    ap.add_argument('--imu', type=int, default=2000000, help='IMU samples for the core throughput run')
    args = ap.parse_args()
    core = core_bench(args.scans, args.imu)
    lat = latency_bench(args.seconds)
    all_ms = lat['lidar'] + lat['imu'] + lat['bumpiness']
    result = {
        'lidar_scans_per_s': core['lidar_scans_per_s'],
        'imu_msgs_per_s': core['imu_msgs_per_s'],
        'bumpiness_msgs_per_s': core['bumpiness_msgs_per_s'],
        'latency_ms_p50': round(percentile(all_ms, 50), 3),
        'latency_ms_p99': round(percentile(all_ms, 99), 3),
        'latency_samples': len(all_ms),
    }
    for key, v in lat.items():
        result['latency_ms_p50_' + key] = round(percentile(v, 50), 3)
        result['latency_ms_p99_' + key] = round(percentile(v, 99), 3)
        result['latency_samples_' + key] = len(v)
    print(json.dumps(result))


if __name__ == '__main__':
    main()
