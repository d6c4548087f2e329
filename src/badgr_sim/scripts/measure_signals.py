#!/usr/bin/env python3
"""Measure the signals the event detectors key on, from the Simulator stepped directly (no ROS):

* IMU roll/pitch-rate magnitude |(wx, wy)| at 1 m/s on each terrain class: mean, and the 5th/95th
  percentiles of 1 s window means (the bumpiness label averages over a window);
* the head-on wall collision at 1 m/s: time of first contact, peak deceleration, body speed and wheel
  (odometry) speed after the impact, gyro magnitude before/after;
* the thick-grass stall: final speed, odometry speed and how far into the patch the robot got;
* achieved yaw rate for commanded yaw rates (skid-steer calibration);
* turning: the bumpiness labeller's figure (mean |(wx, wy)|) and the achieved yaw rate for straight, arc and
  in-place commands on concrete and on grass (grass_concrete world, ground-truth terrain checked).

    python src/badgr_sim/scripts/measure_signals.py [--seeds 3] [--only turning]
Prints one JSON object as its last line.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))

import numpy as np  # noqa: E402

from badgr_sim import world as W  # noqa: E402
from badgr_sim.simulator import SimConfig, Simulator  # noqa: E402


def run(sim, cmd, seconds):
    out = {"imu": [], "odom": [], "ground_truth": []}
    for _ in range(int(round(seconds / sim.control_period_s))):
        r = sim.step(cmd)
        for k in out:
            out[k] += getattr(r, k)
    return out


def flat_world(base, seed):
    w = W.generate("empty", seed)
    w["size_m"] = [30.0, 10.0]
    w["obstacles"] = W._perimeter(30.0, 10.0)
    w["terrain"]["base"] = base
    w["start"] = {"x": -13.0, "y": 0.0, "yaw": 0.0}
    return w


def terrain_stats(seeds):
    res = {}
    for name in ("concrete", "grass", "dirt", "tall_grass"):
        samples, windows = [], []
        for seed in range(seeds):
            sim = Simulator(flat_world(name, seed), SimConfig(seed=seed, camera_enabled=False))
            r = run(sim, (1.0, 0.0), 12.0)
            w = np.array([math.hypot(s.angular_velocity[0], s.angular_velocity[1]) for s in r["imu"][200:]])
            samples.append(w)
            windows.append(w[:len(w) // 100 * 100].reshape(-1, 100).mean(1))
        s, win = np.concatenate(samples), np.concatenate(windows)
        res[name] = {"mean_radps": round(float(s.mean()), 4),
                     "p95_sample_radps": round(float(np.percentile(s, 95)), 4),
                     "window1s_p5_radps": round(float(np.percentile(win, 5)), 4),
                     "window1s_p95_radps": round(float(np.percentile(win, 95)), 4),
                     "window1s_min_radps": round(float(win.min()), 4),
                     "window1s_max_radps": round(float(win.max()), 4)}
    return res


def collision_stats():
    sim = Simulator(W.generate("wall", 0), SimConfig(camera_enabled=False))
    r = run(sim, (1.0, 0.0), 6.0)
    gt = r["ground_truth"]
    t_hit = next(g.stamp for g in gt if g.in_contact)
    imu_t = np.array([s.stamp for s in r["imu"]])
    ax = np.array([s.linear_acceleration[0] for s in r["imu"]])
    gyro = np.array([np.linalg.norm(s.angular_velocity) for s in r["imu"]])
    acc = np.array([np.linalg.norm(s.linear_acceleration - np.array([0, 0, 9.81])) for s in r["imu"]])
    after = [g for g in gt if g.stamp > t_hit + 0.3]
    odom_after = [o.v for o in r["odom"] if o.stamp > t_hit + 0.3]
    before = (imu_t > 1.0) & (imu_t < t_hit - 0.2)
    post = imu_t > t_hit + 0.3
    return {"first_contact_s": round(t_hit, 3), "contact_x_m": round(float(gt[-1].position[0]), 3),
            "peak_decel_mps2": round(float(-ax[(imu_t > t_hit - 0.05) & (imu_t < t_hit + 0.2)].min()), 1),
            "body_speed_after_mps": round(float(np.mean([abs(g.linear_velocity_body[0]) for g in after])), 4),
            "odom_speed_after_mps": round(float(np.mean(odom_after)), 3),
            "odom_speed_after_min_mps": round(float(np.min(odom_after)), 3),
            "gyro_norm_before_radps": round(float(gyro[before].mean()), 4),
            "gyro_norm_after_radps": round(float(gyro[post].mean()), 4),
            "accel_norm_before_mps2": round(float(acc[before].mean()), 3),
            "accel_norm_after_mps2": round(float(acc[post].mean()), 3),
            "contact_force_mean_n": round(float(np.mean([g.contact_force_n for g in after])), 1)}


def thick_stats():
    sim = Simulator(W.generate("thick_grass", 0), SimConfig(camera_enabled=False))
    r = run(sim, (1.0, 0.0), 8.0)
    gt = r["ground_truth"]
    stall = next(g.stamp for g in gt if g.stamp > 1.0 and g.linear_velocity_body[0] < 0.1)
    late = [g for g in gt if g.stamp > stall + 1.0]
    return {"stall_time_s": round(stall, 2),
            "front_edge_depth_m": round(float(gt[-1].position[0] + 0.254 - 2.0), 3),
            "body_speed_stalled_mps": round(float(np.mean([g.linear_velocity_body[0] for g in late])), 4),
            "odom_speed_stalled_mps": round(float(np.mean([o.v for o in r["odom"]
                                                           if o.stamp > stall + 1.0])), 4)}


def yaw_stats():
    out = {}
    for cmd in ((1.0, 0.25), (1.0, 0.5), (1.0, 1.0), (0.0, 1.0), (1.0, -1.0)):
        sim = Simulator(W.generate("empty", 0), SimConfig(camera_enabled=False))
        gt = run(sim, cmd, 3.0)["ground_truth"]
        out["v%.2f_w%.2f" % cmd] = round(float(np.mean([g.angular_velocity_body[2] for g in gt[50:]])), 3)
    return out


def turning_stats(seeds):
    """{terrain: {"v0.8_w1.0": [figure rad/s, achieved yaw rate rad/s], ...}}, 5 s per drive (first 1 s
    dropped), means over noise seeds, from (-6, 0) on concrete and (6, 0) on grass of grass_concrete."""
    out = {}
    for name, cid, start in (("concrete", W.CONCRETE, (-6.0, 0.0)), ("grass", W.GRASS, (6.0, 0.0))):
        out[name] = {}
        for cmd in ((0.8, 0.0), (0.8, 0.5), (0.8, 1.0), (0.0, 1.0)):
            figs, yaws = [], []
            for seed in range(seeds):
                sim = Simulator(W.generate("grass_concrete", 0),
                                SimConfig(seed=seed, camera_enabled=False, lidar_enabled=False))
                sim.reset_pose(start[0], start[1], 0.0)
                r = run(sim, cmd, 5.0)
                gt = [g for g in r["ground_truth"] if g.stamp > 1.0]
                if not all(g.terrain == cid for g in gt):
                    raise RuntimeError("drive %s left the %s" % (cmd, name))
                figs.append(np.mean([math.hypot(s.angular_velocity[0], s.angular_velocity[1])
                                     for s in r["imu"] if s.stamp > 1.0]))
                yaws.append(np.mean([g.angular_velocity_body[2] for g in gt]))
            out[name]["v%.1f_w%.1f" % cmd] = [round(float(np.mean(figs)), 3), round(float(np.mean(yaws)), 3)]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--only", choices=("turning",), help="measure only this group")
    args = ap.parse_args()
    if args.only == "turning":
        print(json.dumps({"turning": turning_stats(args.seeds)}))
        return
    result = {"gyro_roll_pitch_at_1mps": terrain_stats(args.seeds),
              "wall_collision_at_1mps": collision_stats(),
              "thick_grass_at_1mps": thick_stats(), "achieved_yaw_rate_radps": yaw_stats(),
              "turning": turning_stats(args.seeds)}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
