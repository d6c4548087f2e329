#!/usr/bin/env python3
"""Export speed (bag -> HDF5 dataset) against the raw rosbag read speed of the same bags.

    python bench/export.py [--bags BAG_OR_DIR ...] [--count 2] [--duration 120] [--jobs N]

Without --bags it writes COUNT synthetic lz4 bags of DURATION s of sim-like traffic (10 Hz 160x120 rgb8
camera with texture, 10 Hz 360-ray scan, 100 Hz IMU, 50 Hz odometry, 10 Hz cmd_vel, events, status,
heading, 5 Hz GPS) into a temporary directory. Then, in the same run and with the same number of
processes (one per bag, up to --jobs):
  read limit: every message of every bag read (deserialised) with rosbag, nothing else;
  export:     badgr_learning.export.export into a fresh directory; then a second run (all skipped).
Last line: one JSON object with realtime_multiple, mb_per_s, read_limit_mb_per_s and more.
"""

import argparse
import json
import multiprocessing
import os
import resource
import shutil
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'badgr_learning', 'src'))

from badgr_learning.export import export, find_bags  # noqa: E402


def _cpu():
    """CPU seconds of this process and its finished children (the pool workers)."""
    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def _read_all(path):
    import rosbag
    n = 0
    with rosbag.Bag(path) as bag:
        for _ in bag.read_messages():
            n += 1
    return n


def _duration(path):
    import rosbag
    with rosbag.Bag(path) as bag:
        return bag.get_end_time() - bag.get_start_time()


def _write(args):
    from badgr_learning.synthetic import write_synthetic_bag
    path, duration, i = args
    # an obstacle every 20 s (0.5 s collision, 1.5 s reset), bumpy grass 5 s of every 20
    coll = [(t, t + 0.5) for t in range(15, int(duration), 20)]
    resets = [(t + 0.6, t + 2.0) for t, _ in coll]
    bumpy = [(t, t + 5.0) for t in range(3, int(duration), 20)]
    write_synthetic_bag(path, duration_s=duration, t0=1000.0 + 1000 * i, width=160, height=120,
                        textured=True, sensors=True, collisions=coll, resets=resets, bumpy=bumpy)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bags', nargs='*', help='bags or directories (default: synthetic ones)')
    ap.add_argument('--count', type=int, default=2)
    ap.add_argument('--duration', type=float, default=120.0)
    ap.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix='badgr-bench-export-')
    try:
        t = time.time()
        if args.bags:
            bags = find_bags(args.bags)
            generated = False
        else:
            paths = [(os.path.join(tmp, 'bench_%d.bag' % i), args.duration, i) for i in range(args.count)]
            with multiprocessing.get_context('fork').Pool(min(args.jobs, len(paths))) as pool:
                bags = pool.map(_write, paths)
            generated = True
        t_gen = time.time() - t
        jobs = max(1, min(args.jobs, len(bags)))
        size = sum(os.path.getsize(b) for b in bags)
        seconds = sum(_duration(b) for b in bags)
        mb = size / 1e6

        c = _cpu()
        pool = multiprocessing.get_context('fork').Pool(jobs)
        t = time.time()
        msgs = sum(pool.map(_read_all, bags))
        t_read = time.time() - t
        pool.close()
        pool.join()
        cpu_read = _cpu() - c

        out = os.path.join(tmp, 'dataset')
        c = _cpu()
        t = time.time()
        res = export(bags, out, jobs=jobs, progress=False)
        t_export = time.time() - t
        cpu_export = _cpu() - c
        if res['failed']:
            raise SystemExit('export failed: %s' % res['failed'])
        t = time.time()
        res2 = export(bags, out, jobs=jobs, progress=False)
        t_skip = time.time() - t
        steps = res['manifest']['total_steps']
        out_mb = sum(os.path.getsize(os.path.join(out, f)) for f in os.listdir(out)) / 1e6
        result = {
            'bench': 'export', 'bags': len(bags), 'generated': generated, 'generate_s': round(t_gen, 2),
            'bag_seconds': round(seconds, 1), 'bag_mb': round(mb, 1), 'messages': msgs, 'jobs': jobs,
            'cpus': os.cpu_count(),
            'read_limit_s': round(t_read, 3), 'read_limit_mb_per_s': round(mb / t_read, 1),
            'read_limit_realtime_multiple': round(seconds / t_read, 1),
            'export_s': round(t_export, 3), 'mb_per_s': round(mb / t_export, 1),
            'realtime_multiple': round(seconds / t_export, 1),
            'export_vs_read_limit': round(t_read / t_export, 2),
            # CPU seconds: independent of other load on the machine
            'read_limit_cpu_s': round(cpu_read, 3), 'export_cpu_s': round(cpu_export, 3),
            'realtime_multiple_per_cpu_s': round(seconds / cpu_export, 1),
            'load_average_1min': round(os.getloadavg()[0], 2),
            'steps': steps, 'dataset_mb': round(out_mb, 1),
            'skip_run_s': round(t_skip, 3), 'skipped': len(res2['skipped']),
        }
        print(json.dumps(result))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    main()
