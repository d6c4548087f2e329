#!/usr/bin/env python3
"""Effective sample size (sum w)^2 / sum w^2 of the planner's update, horizon_reduction mean against sum.

Renders front-camera frames in simulated worlds (badgr_sim, no ROS), resizes them to the model's image
size (its model.json) as the planner does (area interpolation), and runs the Python reference planner (the
C++ core's math, checked by test/python/test_reference.py) with the default model for a few warm-started
steps per frame, once with the cost averaged over the horizon and once summed, from the same noise. Prints
a markdown table.

    rosrun badgr_eval ess.py [--model M] [--worlds urban:101,offroad:101] [--frames 4] [--steps 5]
"""
import argparse

import numpy as np
import torch

from badgr_eval import experiment as X
from badgr_eval import model_checks
from badgr_planner.reference import ReferencePlanner


def frames(kind, seed, n, hw):
    """n camera frames of world kind:seed, 2 s of driving apart, resized to hw (height, width) [px]."""
    import cv2
    from badgr_sim import world as W
    from badgr_sim.render import camera_frames
    from badgr_sim.simulator import SimConfig, Simulator
    sim = Simulator(W.generate(kind, seed), SimConfig(seed=seed))
    try:
        out = camera_frames(sim, n=n, drive_s=2.0, cmd=(0.8, 0.2))
    finally:
        sim.close()
    return [cv2.resize(f, (hw[1], hw[0]), interpolation=cv2.INTER_AREA) for f in out]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--model', default=X.default_model(), help='model.pt (default: the shipped one)')
    ap.add_argument('--worlds', default='urban:101,offroad:101', help='kind:seed,... (sim worlds)')
    ap.add_argument('--frames', type=int, default=4, help='frames per world, 2 s of driving apart')
    ap.add_argument('--steps', type=int, default=5, help='warm-started planner steps per frame')
    ap.add_argument('--samples', type=int, default=4096)
    ap.add_argument('--gamma', type=float, default=50.0)
    ap.add_argument('--goal', default='20,8', help='goal x,y in the robot frame [m]')
    ap.add_argument('--threads', type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    model = torch.jit.optimize_for_inference(torch.jit.load(args.model))
    meta = model_checks.model_meta(args.model)
    horizon, hw = int(meta['horizon']), model_checks.image_hw(meta)
    goal = tuple(float(v) for v in args.goal.split(','))
    imgs = []
    for spec in args.worlds.split(','):
        kind, seed = spec.split(':')
        imgs += [(spec, f) for f in frames(kind, int(seed), args.frames, hw)]
    ess = {'mean': [], 'sum': []}
    for _, img in imgs:
        image = torch.from_numpy(np.ascontiguousarray(img)[None])
        for red in ess:
            p = ReferencePlanner(model, num_samples=args.samples, gamma=args.gamma, horizon_reduction=red,
                                 horizon=horizon, seed=7)
            for _ in range(args.steps):
                p.step(image, goal)
                ess[red].append(p.ess)
    print('| horizon_reduction | gamma | frames | steps | ESS p50 | ESS min | ESS max | of N |')
    print('|---|---|---|---|---|---|---|---|')
    for red, v in ess.items():
        v = np.array(v)
        print('| %s | %g | %d (%s) | %d | %.1f | %.1f | %.1f | %d |' % (
            red, args.gamma, len(imgs), args.worlds, len(v), np.median(v), v.min(), v.max(), args.samples))


if __name__ == '__main__':
    main()
