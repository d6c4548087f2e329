#!/usr/bin/env python3
"""Benchmark of the simulated Jackal (badgr_sim): real-time factor with every sensor at its default rate,
plus physics, camera (pinhole and fisheye) and LIDAR rates on their own. Prints one JSON object as its last
line.

The library loop drives a collector-like random walk (new command every 0.25 s) with the camera
(160x120 at 10 Hz), LIDAR (360 beams at 10 Hz), IMU (100 Hz), odometry and ground truth (50 Hz), GPS and
compass. real_time_factor is sim seconds per wall second; cpu_real_time_factor per CPU second of this
process (what an idle core gives: on a shared machine the wall figure drops with the load average).
The *_fisheye keys are the same loop with the 170-degree fisheye camera; camera_*_fps are frames per wall
second and camera_*_ms_cpu CPU milliseconds per frame, in --world and (_offroad) the offroad world.

    python bench/sim.py [--world urban] [--seconds 30] [--node]

--node also measures the ROS node (roscore + sim_node at rtf 0, no subscribers) from /clock.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "src", "badgr_sim", "src"))

from badgr_sim import glsetup  # noqa: E402

glsetup.choose_backend()
import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from badgr_sim import world as W  # noqa: E402
from badgr_sim.simulator import SimConfig, Simulator  # noqa: E402


def drive(sim, seconds):
    """Time-correlated random driving like the collector (new command every 0.25 s); returns wall time."""
    rng = np.random.default_rng(0)
    steps = int(round(seconds / sim.control_period_s))
    per_cmd = int(round(0.25 / sim.control_period_s))
    cmd = (1.0, 0.0)
    c0 = time.process_time()
    t0 = time.perf_counter()
    for k in range(steps):
        if k % per_cmd == 0:
            cmd = (float(rng.uniform(0.75, 1.25)), float(np.clip(cmd[1] + rng.normal(0, 0.4), -1, 1)))
        r = sim.step(cmd)
        for g in r.ground_truth:
            if g.flipped:
                sim.reset_pose(*sim.random_free_pose())
    return time.perf_counter() - t0, time.process_time() - c0


def library_rtf(world, seconds, **cfg):
    sim = Simulator(world, SimConfig(**cfg))
    sim.step((0.0, 0.0))
    wall, cpu = drive(sim, seconds)
    sim.close()
    return seconds / wall, seconds / cpu


def per_second(fn, n):
    """Calls of fn per wall second over n calls."""
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return n / (time.perf_counter() - t0)


def frame_rates(world, n=100, **cfg):
    """(frames per wall second, CPU ms per frame) of the camera, along a short drive (frames of different
    poses); the renderer is made on the first frame, before the timing."""
    sim = Simulator(world, SimConfig(**cfg))
    sim.render()
    wall = cpu = 0.0
    for _ in range(n):
        for _ in range(5):
            sim.step((1.0, 0.3))
        c0, t0 = time.process_time(), time.perf_counter()
        sim.render()
        wall += time.perf_counter() - t0
        cpu += time.process_time() - c0
    sim.close()
    return n / wall, 1e3 * cpu / n


def component_rates(world):
    sim = Simulator(world, SimConfig())
    m, d = sim.model, sim.data
    d.ctrl[:] = 1.0 / 0.098
    physics = per_second(lambda: mujoco.mj_step(m, d), 4000)
    sim.render()   # the renderer is made on the first frame
    camera = per_second(sim.render, 100)
    lidar = per_second(sim.scan, 500)
    sim.close()
    fish = Simulator(world, SimConfig(camera_model="fisheye"))   # 5 cube faces and a remap per frame
    fish.render()
    fisheye = per_second(fish.render, 100)
    fish.close()
    return physics, camera, lidar, fisheye


def camera_rates(worlds):
    """{key: value} of frame_rates for the pinhole and the fisheye in each (suffix, world)."""
    out = {}
    for suffix, world in worlds:
        for key, cfg in (("camera", {}), ("camera_fisheye", {"camera_model": "fisheye"})):
            fps, ms = frame_rates(world, **cfg)
            out["%s_drive_fps%s" % (key, suffix)] = round(fps, 1)
            out["%s_ms_cpu%s" % (key, suffix)] = round(ms, 3)
    return out


def node_rtf(world_name, seconds):
    """Start roscore and the node (rtf 0) under a private ROS_HOME/port; rtf from /clock over `seconds`."""
    from badgr_msgs.ports import free_port, own_master_env   # the sourced workspace's (the node needs it)
    port = free_port()
    env = own_master_env(port, tempfile.mkdtemp(prefix="badgr-bench-"))
    procs = [subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        time.sleep(3.0)
        procs.append(subprocess.Popen(["roslaunch", "--wait", "badgr", "sim.launch", "world:=" + world_name,
                                       "rtf:=0"], env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        # the node's CPU time from /proc (utime + stime), found by its unique log directory
        probe = ("import rospy,time,sys,os,subprocess\nfrom rosgraph_msgs.msg import Clock\n"
                 "def cpu():\n"
                 # [_] keeps this probe's own command line from matching the pattern
                 "  pid = subprocess.run(['pgrep','-f','[_]_name:=sim __log:=%s'],"
                 "stdout=subprocess.PIPE,text=True).stdout.split()[0]\n"
                 "  f = open('/proc/%%s/stat' %% pid).read().rsplit(')',1)[1].split()\n"
                 "  return (int(f[11]) + int(f[12])) / os.sysconf('SC_CLK_TCK')\n"
                 "rospy.init_node('bench',anonymous=True)\nc=[]\n"
                 "rospy.Subscriber('/clock',Clock,lambda m:c.append((time.monotonic(),m.clock.to_sec())))\n"
                 "t=time.monotonic()\nwhile not c and time.monotonic()-t<60: time.sleep(0.1)\n"
                 "time.sleep(2.0); a=c[-1]; ca=cpu(); time.sleep(%f); b=c[-1]; cb=cpu()\n"
                 "print((b[1]-a[1])/(b[0]-a[0]), (b[1]-a[1])/(cb-ca))\n" % (env["ROS_HOME"], seconds))
        out = subprocess.run([sys.executable, "-c", probe], env=env, stdout=subprocess.PIPE, text=True,
                             timeout=seconds + 90)
        wall, cpu = out.stdout.strip().splitlines()[-1].split()
        return float(wall), float(cpu)
    finally:
        for p in reversed(procs):
            p.send_signal(2)
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="urban")
    ap.add_argument("--seconds", type=float, default=30.0, help="sim seconds per measurement")
    ap.add_argument("--node", action="store_true", help="also measure the ROS node")
    args = ap.parse_args()
    world = W.generate(args.world, 0)
    offroad_world = W.generate("offroad", 0)
    load0 = os.getloadavg()[0]
    rtf, rtf_cpu = library_rtf(world, args.seconds)
    offroad, offroad_cpu = library_rtf(offroad_world, args.seconds)
    fish, fish_cpu = library_rtf(world, args.seconds, camera_model="fisheye")
    fish_off, fish_off_cpu = library_rtf(offroad_world, args.seconds, camera_model="fisheye")
    physics, camera, lidar, fisheye = component_rates(world)
    cameras = camera_rates([("", world), ("_offroad", offroad_world)])
    result = {"world": args.world, "real_time_factor": round(rtf, 2),
              "real_time_factor_offroad": round(offroad, 2),
              # sim seconds per CPU second of this process: the wall-clock factor on an otherwise idle core
              "cpu_real_time_factor": round(rtf_cpu, 2),
              "cpu_real_time_factor_offroad": round(offroad_cpu, 2),
              "real_time_factor_fisheye": round(fish, 2),
              "real_time_factor_offroad_fisheye": round(fish_off, 2),
              "cpu_real_time_factor_fisheye": round(fish_cpu, 2),
              "cpu_real_time_factor_offroad_fisheye": round(fish_off_cpu, 2),
              "load_average_1min": round(os.getloadavg()[0], 2),
              "load_average_1min_start": round(load0, 2),
              "physics_steps_per_s": round(physics), "physics_real_time_factor": round(physics * 0.005, 1),
              "camera_fps": round(camera, 1), "camera_fisheye_fps": round(fisheye, 1),
              "lidar_scans_per_s": round(lidar, 1), **cameras,
              "camera": "160x120", "lidar_beams": 360, "sim_seconds": args.seconds,
              "machine": "%s %s, %d cores" % (platform.machine(), platform.system(), os.cpu_count())}
    if args.node:
        wall, cpu = node_rtf(args.world, min(args.seconds, 20.0))
        result["node_real_time_factor"] = round(wall, 2)
        result["node_cpu_real_time_factor"] = round(cpu, 2)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
