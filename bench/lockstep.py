#!/usr/bin/env python3
"""Benchmark of lockstep evaluation: BADGR episodes of the whole stack (navigate.launch lockstep:=true: sim
node, detectors, planner nodelet) as fast as the machine computes them. Prints one JSON object as its last
line.

Two batches through badgr_eval's runner, as `rosrun badgr_eval run` does them (a ROS master per episode,
world build and model load included in the batch's wall time, not in an episode's rtf_achieved):
  one:  one episode (urban seed 101, urban.yaml's first pair), --jobs 1
  two:  that episode and off-road seed 101 (offroad.yaml's third pair) side by side, --jobs 2
Keys per batch: rtf_achieved of each episode (its sim time over its wall time, first plan to outcome),
rtf_sum (the episodes' rtf_achieved added: the aggregate while they run side by side), sim_s_per_wall_s
(all sim time over the batch's wall time, start-up included), sim_s_per_cpu_s (over the CPU seconds of every
process of the batch: a figure the other load of a shared machine barely moves), outcomes; and the load.

    python bench/lockstep.py [--sim-time 60] [--latency 0.05]
"""
import argparse
import json
import os
import resource
import sys
import tempfile
import time

import yaml

URBAN = {"type": "urban", "seed": 101, "pairs": [{"start": [5.5, 1.1, 2.514], "goal": [-11.3, 13.3]}]}
OFFROAD = {"type": "offroad_dense", "seed": 101,
           "pairs": [{"start": [-7.3, -6.3, 1.445], "goal": [-4.7, 14.3]}]}


def cpu_children_s():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def batch(name, worlds, jobs, sim_time, latency, root):
    from badgr_eval import runner
    exp = {"name": "bench_lockstep_" + name, "lockstep": True, "latency_s": latency,
           "sim_time_cap_s": sim_time, "worlds": worlds, "methods": [{"name": "badgr", "policy": "badgr"}]}
    path = os.path.join(root, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(exp, f, sort_keys=False)
    cpu0, t0 = cpu_children_s(), time.monotonic()
    records, _ = runner.run_experiment(path, os.path.join(root, name), jobs=jobs, progress=False,
                                       summarize=False)
    wall, cpu = time.monotonic() - t0, cpu_children_s() - cpu0
    sim_s = sum(r.get("sim_time_s") or 0.0 for r in records)
    rtfs = [r.get("rtf_achieved") for r in records]
    return {"jobs": jobs, "episodes": len(records), "outcomes": sorted(r["outcome"] for r in records),
            "rtf_achieved": rtfs, "rtf_sum": round(sum(x or 0.0 for x in rtfs), 2),
            "sim_s_per_wall_s": round(sim_s / wall, 2),
            "sim_s_per_cpu_s": round(sim_s / cpu, 2) if cpu else None,
            "wall_s": round(wall, 1), "sim_s": round(sim_s, 1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim-time", type=float, default=60.0, help="sim-time cap of each episode [s]")
    ap.add_argument("--latency", type=float, default=0.05, help="latency_s [s of sim time]")
    a = ap.parse_args()
    out = {"sim_time_cap_s": a.sim_time, "latency_s": a.latency, "cores": os.cpu_count(),
           "load_1min_before": round(os.getloadavg()[0], 2)}
    with tempfile.TemporaryDirectory(prefix="bench_lockstep_") as root:
        out["one"] = batch("one", [URBAN], 1, a.sim_time, a.latency, root)
        out["two"] = batch("two", [URBAN, OFFROAD], 2, a.sim_time, a.latency, root)
    out["load_1min_after"] = round(os.getloadavg()[0], 2)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
