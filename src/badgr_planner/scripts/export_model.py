#!/usr/bin/env python3
"""Export a model of the paper's architecture (badgr_learning.model.BadgrModel) to the planner contract.

    export_model.py OUT_DIR [--seed S] [--init CHECKPOINT]

Without --init the weights are PyTorch's default initialisation from the seed: a random model for
tests and latency benchmarks (it knows nothing about the world). With --init a training checkpoint
(a state_dict or {'model': state_dict}) is loaded first. Writes OUT_DIR/model.pt and OUT_DIR/model.json
(badgr_learning's metadata). The module is traced and frozen; the planner runs optimize_for_inference
after loading, because a module optimised in Python does not survive torch.jit.save/load (its MKLDNN
weight constants are not serialised: loading fails with "required keyword attribute 'value' is
undefined"). The saved file is loaded back and checked against eager for N = 1, 7 and 64.
"""
import argparse
import json
import os
import sys

import torch

from badgr_learning.model import BadgrModel, ShippedModel, model_metadata


def export(out_dir, seed=0, init=None, tol=1e-4):
    torch.manual_seed(seed)
    model = BadgrModel()
    if init:
        state = torch.load(init, map_location='cpu')
        model.load_state_dict(state.get('model', state) if isinstance(state, dict) else state)
    model.eval()
    shipped = ShippedModel(model).eval()
    g = torch.Generator().manual_seed(seed)
    img = torch.randint(0, 256, (1, model.image_height, model.image_width, 3), dtype=torch.uint8, generator=g)

    def acts(n):
        r = torch.rand(n, model.horizon, 2, generator=g)
        return model.action_mid - model.action_half + 2 * model.action_half * r

    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, 'model.pt')
    with torch.no_grad():
        traced = torch.jit.freeze(torch.jit.trace(shipped, (img, acts(64)), check_trace=False).eval())
        torch.jit.save(traced, path + '.tmp')
        loaded = torch.jit.optimize_for_inference(torch.jit.load(path + '.tmp'))
        worst = 0.0
        for n in (1, 7, 64):
            a = acts(n)
            for _ in range(2):
                got = loaded(img, a)
            for x, y in zip(got, shipped(img, a)):
                if x.shape != y.shape:
                    raise RuntimeError('saved model output shape %s != eager %s for N=%d'
                                       % (tuple(x.shape), tuple(y.shape), n))
                worst = max(worst, float((x - y).abs().max()))
    if worst > tol:
        raise RuntimeError('saved model differs from eager by %.3g > %.1g' % (worst, tol))
    os.replace(path + '.tmp', path)
    cfg = {'source': 'badgr_planner/scripts/export_model.py', 'seed': seed, 'init': init or 'random'}
    with open(os.path.join(out_dir, 'model.json'), 'w') as f:
        json.dump(model_metadata(model, cfg), f, indent=1, sort_keys=True)
        f.write('\n')
    return worst


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('out_dir')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--init', default=None, help='checkpoint to load before export')
    args = ap.parse_args(argv)
    worst = export(args.out_dir, args.seed, args.init)
    print('exported %s/model.pt (saved + reloaded vs eager max diff %.2g)' % (args.out_dir, worst))
    return 0


if __name__ == '__main__':
    sys.exit(main())
