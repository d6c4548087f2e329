"""Did the optimizer find the plan its model likes best? The executed plans of a bagged run against constant
yaw rates, scored by the model on the very frame each was planned on.

`plan_check` reads a bag with the camera and planner/plan (`rosrun badgr_eval run ... --bags`), and for each
plan (one every --every-s of plan stamps) runs the model on the image the plan was made from for the
executed sequence and for the yaw rate held constant at K values over the limits, and scores them with the
planner's reward (badgr_planner.reference: the same arithmetic as the C++ core, parity-tested). A constant
command that beats the executed plan by a wide margin means the sampler never offered it, or the weighted
mean of the samples blurred two ways round an obstacle into one through it.

    rosrun badgr_eval plan_check BAG [--model M] [--every-s 1] [--last-s S] [--constants 41] [--margin 0.05]

Prints one row per plan and a JSON summary as the last line: plans checked, how many a constant beat by more
than the margin, the mean and largest gap.
"""
import argparse
import json
import math
import os

import numpy as np

from badgr_eval import experiment as X
from badgr_eval import plan_bag
from badgr_eval.model_checks import constant_commands, image_hw, model_meta


def constant_sequences(horizon, n, planner):
    """[n, H, 2] sequences holding model_checks.constant_commands(n, planner): the planner's fixed speed
    and w evenly over its yaw-rate limits (low to high)."""
    import torch
    return torch.tensor([[list(c)] * horizon for c in constant_commands(n, planner)], dtype=torch.float32)


def check_plan(model, image, executed, goal, constants, planner):
    """Rewards of the executed sequence [H, 2] and of each constant sequence [K, H, 2] on one image
    [1, h, w, 3] uint8; goal (x, y) in base_link; planner: a ReferencePlanner (reward weights, reduction).
    Returns (executed reward, constant rewards [K], executed collision [H])."""
    import torch
    acts = torch.cat([torch.as_tensor(executed, dtype=torch.float32)[None], constants], 0)
    with torch.no_grad():
        # one image for all sequences, as the planner calls it: the shipped PlanningModule encodes image [1]
        # once (a batch of images fails in its step-0 GEMM, shaped for one)
        coll, bump, pos = model(image[:1], acts)
        r = planner.reward(coll, bump, pos, acts, goal)
    return float(r[0]), r[1:].numpy(), coll[0].numpy()


def _rgb(im):
    """The camera frame as uint8 [h, w, 3] RGB: only the colour encodings the model was trained on."""
    try:
        return plan_bag.rgb(im)
    except ValueError as e:
        raise SystemExit("plan_check: camera frame: %s" % e)


def run(bag_path, model_path, every_s=1.0, last_s=None, n_constants=41, margin=0.05, planner_over=None):
    import cv2
    import rosbag
    import torch
    from badgr_learning.model import load_for_inference
    from badgr_planner.reference import ReferencePlanner
    meta = model_meta(model_path)
    hw, H = image_hw(meta), int(meta["horizon"])
    net = load_for_inference(model_path)
    cfg = X.planner_defaults()
    cfg.update(planner_over or {})
    ref = ReferencePlanner(net, horizon=H, alpha_pos=float(cfg["alpha_pos"]),
                           alpha_bumpy=float(cfg["alpha_bumpy"]),
                           action_magnitude_weight=float(cfg["action_magnitude_weight"]),
                           action_smoothness_weight=float(cfg["action_smoothness_weight"]),
                           horizon_reduction=cfg["horizon_reduction"],
                           goal_angle_form=cfg["goal_angle_form"],
                           goal_sigmoid_center=float(cfg["goal_sigmoid_center"]),
                           goal_sigmoid_scale=float(cfg["goal_sigmoid_scale"]))
    consts = constant_sequences(H, n_constants, cfg)
    ws = consts[:, 0, 1].numpy()
    rows = []
    with rosbag.Bag(bag_path) as bag:
        t_img, t_plan = (plan_bag.topic(bag, s, "plan_check") for s in ("camera/image_raw", "planner/plan"))
        images = {m.header.stamp.to_nsec(): m for _, m, _ in bag.read_messages([t_img])}
        plans = [m for _, m, _ in bag.read_messages([t_plan])]
    driving = [p for p in plans if len(p.angular_radps) == H]
    if plans and not driving:
        raise SystemExit("plan_check: no plan in %s has the model's %d steps (another model or policy?)"
                         % (bag_path, H))
    end = max((p.header.stamp.to_sec() for p in driving), default=0.0)
    last = None
    for p in driving:
        t = p.header.stamp.to_sec()
        im = images.get(p.header.stamp.to_nsec())
        early = last_s is not None and t < end - last_s
        if im is None or early or (last is not None and t - last < every_s):
            continue
        last = t
        small = cv2.resize(_rgb(im), (hw[1], hw[0]), interpolation=cv2.INTER_AREA)
        img = torch.from_numpy(np.ascontiguousarray(small))[None]
        d, b = p.goal_distance_m, p.goal_bearing_rad
        goal = (d * math.cos(b), d * math.sin(b))
        executed = np.stack([p.linear_mps, p.angular_radps], 1)
        r_exe, r_const, coll = check_plan(net, img, executed, goal, consts, ref)
        k = int(np.argmax(r_const))
        rows.append({"t": t, "goal_bearing_rad": b, "executed_w0": float(p.angular_radps[0]),
                     "executed_reward": r_exe, "executed_collision_max": float(coll.max()),
                     "best_constant_w": float(ws[k]), "best_constant_reward": float(r_const[k]),
                     "gap": float(r_const[k] - r_exe)})
    gaps = [r["gap"] for r in rows]
    summary = {"bag": os.path.basename(bag_path), "plans": len(rows),
               "beaten_by_margin": int(sum(g > margin for g in gaps)), "margin": margin,
               "gap_mean": float(np.mean(gaps)) if gaps else None,
               "gap_max": float(max(gaps)) if gaps else None}
    return rows, summary


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag")
    ap.add_argument("--model", default=None, help="model.pt (default: the shipped one)")
    ap.add_argument("--every-s", type=float, default=1.0, help="one plan per this many seconds of plans")
    ap.add_argument("--last-s", type=float, default=None, help="only the plans of the bag's last S seconds")
    ap.add_argument("--constants", type=int, default=41,
                    help="constant yaw rates tried, evenly over the limits")
    ap.add_argument("--margin", type=float, default=0.05, help="reward gap counted as beaten [-]")
    ap.add_argument("--planner", default=None, help="YAML of planner overrides (alpha_pos, ...)")
    args = ap.parse_args(argv)
    if args.constants < 1 or args.every_s < 0:
        ap.error("--constants must be >= 1 and --every-s >= 0")
    over = None
    if args.planner:
        import yaml
        with open(args.planner) as f:
            over = yaml.safe_load(f) or {}
    rows, summary = run(args.bag, args.model or X.default_model(), args.every_s, args.last_s, args.constants,
                        args.margin, over)
    print("| t [s] | goal bearing [rad] | executed w0 | executed R (coll max) | best constant w | its R "
          "| gap |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %.2f | %+.2f | %+.2f | %+.3f (%.2f) | %+.2f | %+.3f | %+.3f |" % (
            r["t"], r["goal_bearing_rad"], r["executed_w0"], r["executed_reward"],
            r["executed_collision_max"], r["best_constant_w"], r["best_constant_reward"], r["gap"]))
    print(json.dumps(summary))
    return 0
