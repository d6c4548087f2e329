#!/usr/bin/env python3
"""How fast badgr_drivers.cores labels in-process: a recorded test bag (wall_urban.bag, 44.7 s of sim time)
read into memory once, then fed REPS times through LidarCollisionEvents, ImuCollisionEvents and
BumpinessEvents (the shells' call sequence on the bound C++ cores), as a data generator would.

Rates are per second of this process's CPU time (time.process_time: less sensitive to other load on a
shared machine than wall time; wall time is given too). The last line is one JSON object:
sim_s_per_cpu_s (sim time labelled per CPU second, all three detectors), imu_samples_per_s, scans_per_s,
us_per_imu_sample (both IMU detectors), us_per_scan, raw_core_share (the share of the IMU time spent in
the bare ImuCollision.add_imu calls: the rest is the glue and the second detector).

Usage: python3 src/badgr_drivers/bench/cores_py.py [--reps N]
"""
import argparse
import json
import os
import time

import rosbag
import rospkg

from badgr_drivers import cores
from badgr_drivers.params import detector_params


def load(bag_path):
    """[(kind, values)] in record order: ('scan', args), ('imu', (t, a, w)), ('odom', (t, v)), ('cmd', (t, v))
    and the bag's duration [s]."""
    out = []
    with rosbag.Bag(bag_path) as bag:
        for topic, m, t in bag.read_messages(topics=['scan', 'imu/data', 'odometry/filtered', 'cmd_vel']):
            if topic == 'scan':
                out.append(('scan', (m.angle_min, m.angle_increment, m.range_min, m.range_max, m.ranges)))
            elif topic == 'imu/data':
                a, w = m.linear_acceleration, m.angular_velocity
                out.append(('imu', (m.header.stamp.to_sec(), (a.x, a.y, a.z), (w.x, w.y, w.z))))
            elif topic == 'odometry/filtered':
                out.append(('odom', (m.header.stamp.to_sec(), m.twist.twist.linear.x)))
            else:
                out.append(('cmd', (t.to_sec(), m.linear.x)))
        duration_s = bag.get_end_time() - bag.get_start_time()
    return out, duration_s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--reps', type=int, default=5)
    args = ap.parse_args()
    pkg = rospkg.RosPack().get_path('badgr_drivers')
    msgs, duration_s = load(os.path.join(pkg, 'test', 'bags', 'wall_urban.bag'))
    params, imu_profile = detector_params('sim')
    n_imu = sum(1 for k, _ in msgs if k == 'imu')
    n_scan = sum(1 for k, _ in msgs if k == 'scan')

    cpu = {'imu': 0.0, 'scan': 0.0, 'other': 0.0}
    events = 0
    wall0, cpu0 = time.perf_counter(), time.process_time()
    for _ in range(args.reps):
        lidar = cores.LidarCollisionEvents(params['lidar_collision_detector'])
        imu = cores.ImuCollisionEvents(params['imu_collision_detector'], imu_profile)
        bump = cores.BumpinessEvents(params['bumpiness_labeller'], imu_profile)
        for kind, v in msgs:
            c = time.process_time()
            if kind == 'imu':
                events += len(imu.add_imu(*v)) + len(bump.add_imu(*v))
            elif kind == 'scan':
                events += lidar.add_scan(*v) is not None
            elif kind == 'odom':
                imu.add_odometry(*v)
            else:
                imu.add_command(*v)
            cpu['imu' if kind == 'imu' else 'scan' if kind == 'scan' else 'other'] += time.process_time() - c
    cpu_s, wall_s = time.process_time() - cpu0, time.perf_counter() - wall0

    # The bare core on the same samples (already in base_link: the sim's IMU is mounted upright).
    core = cores.ImuCollision(cores.ImuCollisionConfig.from_dict(params['imu_collision_detector']))
    c = time.process_time()
    for _ in range(args.reps):
        core.reset()
        for kind, v in msgs:
            if kind == 'imu':
                core.add_imu(*v)
    raw_s = time.process_time() - c

    result = {
        'bag': 'wall_urban.bag', 'reps': args.reps, 'sim_s': round(duration_s * args.reps, 1),
        'cpu_s': round(cpu_s, 3), 'wall_s': round(wall_s, 3), 'events': events,
        'sim_s_per_cpu_s': round(duration_s * args.reps / cpu_s, 1),
        'imu_samples_per_s': round(n_imu * args.reps / cpu['imu']),
        'scans_per_s': round(n_scan * args.reps / cpu['scan']),
        'us_per_imu_sample': round(1e6 * cpu['imu'] / (n_imu * args.reps), 2),
        'us_per_scan': round(1e6 * cpu['scan'] / (n_scan * args.reps), 2),
        'raw_core_share': round(raw_s / cpu['imu'], 3),
    }
    print(json.dumps(result))


if __name__ == '__main__':
    main()
