#!/usr/bin/env python3
"""Export a model of the paper's architecture (badgr_learning.model.BadgrModel) to the planner contract.

    export_model.py OUT_DIR [--seed S] [--init CHECKPOINT] [--config YAML ...]

The model's image size, H and action limits are a training config's (train.load_config: the defaults,
then the --config files, as for `train`). Without --init the weights are PyTorch's default initialisation
from the seed: a random model for tests and latency benchmarks (it knows nothing about the world). With
--init a training checkpoint (a state_dict or {'model': state_dict}) is loaded first. Writes
OUT_DIR/model.pt and OUT_DIR/model.json through badgr_learning's own export (traced, frozen; the planner
runs optimize_for_inference after loading, because an optimised module does not survive
torch.jit.save/load).
"""
import argparse
import sys

import torch

from badgr_learning.model import BadgrModel, export_torchscript
from badgr_learning.train import load_config


def export(out_dir, seed=0, init=None, config=None):
    """config: training config YAML path(s) over the defaults (None: the defaults)."""
    model_cfg = load_config(config)
    torch.manual_seed(seed)
    model = BadgrModel.from_config(model_cfg)
    if init:
        state = torch.load(init, map_location='cpu')
        model.load_state_dict(state.get('model', state) if isinstance(state, dict) else state)
    cfg = {'source': 'badgr_learning/scripts/export_model.py', 'seed': seed, 'init': init or 'random'}
    return export_torchscript(model, out_dir, config=cfg)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('out_dir')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--init', default=None, help='checkpoint to load before export')
    ap.add_argument('--config', metavar='YAML', action='append',
                    help='training config the model is shaped by (repeatable, later files win)')
    args = ap.parse_args(argv)
    worst = export(args.out_dir, args.seed, args.init, args.config)
    print('exported %s/model.pt (saved and reloaded vs eager: max diff %.2g)' % (args.out_dir, worst))
    return 0


if __name__ == '__main__':
    sys.exit(main())
