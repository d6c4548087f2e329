#!/usr/bin/env python3
"""Benchmark of `generate` (badgr_learning.generate): labelled data at machine speed, every sensor and the
detectors on (badgr_drivers.cores: LIDAR collision in urban worlds, IMU collision in off-road ones, the
bumpiness labeller in both). Prints one JSON object as its last line.

A plan of `--worlds` runs (`--kinds`: the world types and detectors they cycle through, default urban with
the LIDAR detector and offroad with the IMU one; seeds 1, 2, ...) of `--seconds` sim seconds each
is generated into a scratch folder with `--jobs` processes, as `rosrun badgr_learning generate` does it
(process start, world build, renderer, labelling and the HDF5 files included). Keys:
sim_s_per_wall_s (sim seconds of all worlds per wall second: the aggregate real-time factor),
labelled_steps_per_s (kept 4 Hz dataset steps per wall second), jobs, camera, sim_s_per_cpu_s (per CPU
second of the workers: an idle core's figure) and the machine's load.

    python bench/generate.py [--jobs 2] [--worlds 2] [--seconds 300] [--camera pinhole|fisheye]
                             [--kinds urban:lidar,offroad:imu]
"""
import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "src", "badgr_learning", "src"))

from badgr_learning.generate import runner  # noqa: E402
from badgr_learning.generate.plan import parse_plan  # noqa: E402


def _cpu_s():
    """User + system CPU seconds of this process and its finished children (the worker processes)."""
    import resource
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--worlds", type=int, default=2, help="world runs (urban, offroad alternating)")
    ap.add_argument("--seconds", type=float, default=300.0,
                    help="sim seconds per world run (300: a collection plan's world)")
    ap.add_argument("--camera", default="pinhole", choices=("pinhole", "fisheye"))
    ap.add_argument("--kinds", default="urban:lidar,offroad:imu",
                    help="the world types and detectors the runs cycle through, WORLD:DETECTOR,...")
    args = ap.parse_args()
    try:
        import badgr_drivers.cores  # noqa: F401  (the detectors: the benchmark runs with them on)
    except ImportError as e:
        sys.exit("bench/generate: the detectors' binding badgr_drivers.cores is not built (%s): "
                 "scripts/build" % e)
    kinds = [tuple(k.split(":")) for k in args.kinds.split(",")]
    if any(len(k) != 2 for k in kinds):
        sys.exit("bench/generate: --kinds: expected WORLD:DETECTOR,..., got %r" % args.kinds)
    worlds = [{"world": kinds[i % len(kinds)][0], "seeds": [1 + i // len(kinds)],
               "detector": kinds[i % len(kinds)][1]}
              for i in range(args.worlds)]
    plan = parse_plan({"camera": args.camera, "duration_s": args.seconds, "worlds": worlds}, "bench plan")
    out = tempfile.mkdtemp(prefix="badgr-bench-generate-")
    try:
        load0 = os.getloadavg()[0]
        t0 = time.perf_counter()
        cpu0 = _cpu_s()
        res = runner.generate(plan, out, jobs=args.jobs, progress=False, log=lambda m: None)
        wall = time.perf_counter() - t0
        cpu = _cpu_s() - cpu0
        if res["failed"]:
            sys.exit("bench/generate: %s" % "; ".join(f["error"] for f in res["failed"]))
        gen = res["generated"]
        sim_s = sum(g["summary"]["sim_s"] for g in gen)
        steps = sum(g["entry"]["steps"] for g in gen)
        per_world = [g["summary"]["sim_s"] / g["summary"]["wall_s"] for g in gen]
        result = {
            "sim_s_per_wall_s": round(sim_s / wall, 2),
            "labelled_steps_per_s": round(steps / wall, 1),
            "jobs": args.jobs, "camera": args.camera, "kinds": args.kinds, "worlds": len(gen),
            "sim_seconds": round(sim_s, 1),
            "wall_s": round(wall, 2), "labelled_steps": steps,
            # sim seconds per CPU second of this process and its workers: what one idle core gives (on a
            # shared machine the wall figures drop with the load average; jobs x this is an idle machine's
            # aggregate if the jobs scale)
            "sim_s_per_cpu_s": round(sim_s / cpu, 2), "cpu_s": round(cpu, 1),
            # one world's loop alone (its own process; start-up and file writing excluded)
            "world_sim_s_per_wall_s": [round(x, 2) for x in sorted(per_world)],
            "frames_rendered": sum(g["summary"]["frames_rendered"] for g in gen),
            "collisions": sum(g["entry"]["stats"]["collisions"] for g in gen),
            "dataset_mb": round(sum(os.path.getsize(os.path.join(out, g["entry"]["file"]))
                                    for g in gen) / 1e6, 1),
            "load_average_1min": [round(load0, 2), round(os.getloadavg()[0], 2)],
            "machine": "%s %s, %d cores" % (platform.machine(), platform.system(), os.cpu_count()),
        }
    finally:
        shutil.rmtree(out, ignore_errors=True)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
