"""Offline metrics of trained models on dataset files: `rosrun badgr_learning evaluate`.

    evaluate --model NAME=MODEL [--model ...] --data NAME=FILE_OR_DIR[,FILE...] [--data ...] [--json OUT]

MODEL is a run directory, a model.pt (its model_state.pt beside it) or a model_state.pt, as for
`train --init`. Each --data set is one or more dataset files or directories (all their non-empty files).
Every model is judged on every set with train.evaluate (the holdout metrics of training: collision and
bumpy AUC, position error against the true displacement); prints a markdown table, and with --json writes
{"SET/MODEL": {collision_auc, bumpy_auc, position_error_m, loss, windows}}.
"""
import argparse
import json
import math
import os
import sys

import torch

from badgr_learning import train as T
from badgr_learning.dataset import WindowDataset, dataset_files
from badgr_learning.model import BadgrModel


def _named(text, what):
    name, sep, value = text.partition('=')
    if not sep or not name or not value:
        raise ValueError('--%s %r: expected NAME=VALUE' % (what, text))
    return name, value


def _files(spec):
    out = []
    for p in spec.split(','):
        out += dataset_files(p) if os.path.isdir(p) else [p]
    return out


def evaluate_models(models, sets, cfg=None):
    """{(set, model): metrics} for models {name: path} on sets {name: [files]}."""
    cfg = cfg or T.load_config()
    torch.set_num_threads(int(cfg['threads']) or torch.get_num_threads())
    nets = {}
    for name, path in models.items():
        net = BadgrModel.from_config(cfg)
        T.load_init_weights(net, path)
        nets[name] = net
    out = {}
    for sname, files in sets.items():
        ds = WindowDataset(files, horizon=cfg['horizon'], action_low=cfg['action_low'],
                           action_high=cfg['action_high'])
        for mname, net in nets.items():
            m = T.evaluate(net, ds, cfg, torch.device('cpu'))
            out[(sname, mname)] = {'collision_auc': m['collision']['auc'], 'bumpy_auc': m['bumpy']['auc'],
                                   'position_error_m': m['position']['mean_error_m'], 'loss': m['loss'],
                                   'windows': m['windows']}
    return out


def table(res):
    def f(v):
        return '-' if v is None or (isinstance(v, float) and math.isnan(v)) else '%.3f' % v
    lines = ['| data | model | collision AUC | bumpy AUC | position error [m] | loss | windows |',
             '|---|---|---|---|---|---|---|']
    for (s, m), r in res.items():
        lines.append('| %s | %s | %s | %s | %s | %s | %d |' % (
            s, m, f(r['collision_auc']), f(r['bumpy_auc']), f(r['position_error_m']), f(r['loss']),
            r['windows']))
    return '\n'.join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog='evaluate', description=__doc__.splitlines()[0],
                                 epilog=__doc__.split('\n\n', 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--model', action='append', required=True, metavar='NAME=MODEL')
    ap.add_argument('--data', action='append', required=True, metavar='NAME=FILE_OR_DIR[,...]')
    ap.add_argument('--config', action='append', metavar='YAML', help='training config(s) (model shape, dt)')
    ap.add_argument('--json', metavar='OUT', help='also write the metrics as JSON')
    args = ap.parse_args(argv)
    try:
        models = dict(_named(m, 'model') for m in args.model)
        sets = {n: _files(v) for n, v in (_named(d, 'data') for d in args.data)}
        res = evaluate_models(models, sets, T.load_config(args.config))
    except (ValueError, FileNotFoundError, OSError) as e:
        print('evaluate: error: %s' % e, file=sys.stderr)
        return 2
    print(table(res))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump({'%s/%s' % k: v for k, v in res.items()}, f, indent=1, sort_keys=True,
                      default=lambda x: None)
            f.write('\n')
    return 0
