"""Several trained models (training seeds of one recipe) as one model.pt the planner runs unchanged.

`rosrun badgr_learning ensemble --model RUN_OR_PT ... [--caution K] --out DIR`: the members' model.pt
(TorchScript, as train exports them) become submodules of one module with a single model's inputs and
outputs (image uint8 [1, H, W, 3], actions [N, H, 2] -> collision_prob [N, H], bumpy_prob [N, H],
position [N, H, 2]), traced and frozen as export_torchscript does for one model; DIR/model.json is a model's
contract (the members', which must agree) plus `ensemble` (the member count), `caution` and `members`
(each one's model.pt sha256 and holdout figures), DIR/member_metrics.json each member's metrics.json.

Outputs: the members' mean of each output; with caution K > 0 the collision probability is
clamp(mean + K * std, 0, 1), std the members' sample standard deviation (n - 1, as seeds.json's spread), so
the collision cost rises where the members disagree (the paper's open problem: caution in unfamiliar places).
"""
import argparse
import datetime
import math
import os
import re
import sys
import warnings

import torch
import torch.nn as nn

from badgr_learning import planning_module
from badgr_learning.fileio import read_json, sha256_file, write_json_atomic
from badgr_learning.model import load_for_inference, load_metadata_checked, model_camera, strip_debug_info

# model.json keys every member must share (the planner's contract); `camera` compared normalised
# (absent = pinhole, as the planner reads it)
CONTRACT_KEYS = ('version', 'image_height', 'image_width', 'image_channels', 'image_encoding', 'horizon',
                 'dt', 'action_names', 'action_low', 'action_high', 'outputs', 'camera')
MEMBER_METRICS = 'member_metrics.json'


class EnsembleError(ValueError):
    """A member that cannot be found or read, or one whose contract is not the others'."""


class Ensemble(nn.Module):
    """forward(image, actions) as one model.pt: the members' mean collision (+ caution * their std, clamped
    to [0, 1]), mean bumpy probability and mean position."""

    def __init__(self, members, caution=0.0):
        super().__init__()
        if len(members) < 2:
            raise EnsembleError('an ensemble needs 2 or more members, got %d' % len(members))
        if not (math.isfinite(caution) and caution >= 0.0):
            raise EnsembleError('caution must be a finite number >= 0, got %r' % (caution,))
        self.members = nn.ModuleList(members)
        self.caution = float(caution)

    def forward(self, image, actions):
        coll, bump, pos = [], [], []
        for m in self.members:
            c, b, p = m(image, actions)
            coll.append(c)
            bump.append(b)
            pos.append(p)
        c = torch.stack(coll)
        collision = c.mean(0)
        if self.caution > 0.0:
            collision = torch.clamp(collision + self.caution * c.std(0), 0.0, 1.0)
        return collision, torch.stack(bump).mean(0), torch.stack(pos).mean(0)


def member_paths(source):
    """The model.pt files of one --model argument: a model.pt (or any .pt with model.json beside it), a
    train output folder (its model.pt), or a `train --seeds` folder (every seed_<k>/model.pt, by k)."""
    if os.path.isfile(source):
        return [source]
    if os.path.isdir(source):
        if os.path.isfile(os.path.join(source, 'model.pt')):
            return [os.path.join(source, 'model.pt')]
        seeds = sorted((int(m.group(1)), name) for name in os.listdir(source)
                       for m in [re.fullmatch(r'seed_(\d+)', name)]
                       if m and os.path.isfile(os.path.join(source, name, 'model.pt')))
        if seeds:
            return [os.path.join(source, name, 'model.pt') for _, name in seeds]
        raise EnsembleError('%s: no model.pt in it (nor in seed_<k>/ folders of a train --seeds run)'
                            % source)
    raise EnsembleError('%s: no such model.pt or train output folder' % source)


def _same(a, b):
    """Contract values equal: numbers (and lists of numbers) within 1e-6 relative, as the planner checks."""
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) <= 1e-6 * max(1.0, abs(b))
    return a == b


def read_members(paths):
    """[(model.pt path, its model.json)] with every member's contract checked against the first's; one
    EnsembleError naming the field, both members and both values otherwise."""
    members = []
    for p in paths:
        js = os.path.join(os.path.dirname(os.path.abspath(p)), 'model.json')
        if not os.path.isfile(js):
            raise EnsembleError('%s: no model.json beside it (the planner contract of a model.pt)' % p)
        try:
            meta = load_metadata_checked(js, {})
        except ValueError as e:
            raise EnsembleError(str(e))
        if meta.get('ensemble'):
            raise EnsembleError('%s is itself an ensemble of %s models: pass its members instead'
                                % (p, meta['ensemble']))
        meta = dict(meta, camera=model_camera(meta))
        members.append((p, meta))
    if len(members) < 2:
        raise EnsembleError('an ensemble needs 2 or more models, got %d' % len(members))
    first_path, first = members[0]
    for p, meta in members[1:]:
        for k in CONTRACT_KEYS:
            if not _same(meta.get(k), first.get(k)):
                raise EnsembleError('members disagree on %s: %r in %s, %r in %s'
                                    % (k, first.get(k), first_path, meta.get(k), p))
    return members


def _shared_config(metas):
    """(the training config keys every member has with the same value, each member's others)."""
    configs = [m.get('config') or {} for m in metas]
    keys = set().union(*configs)
    shared = {k: configs[0][k] for k in keys if all(k in c and c[k] == configs[0][k] for c in configs)}
    return shared, [{k: v for k, v in c.items() if k not in shared} for c in configs]


def _headline(metrics):
    """A member's holdout figures from its metrics.json (train.headline), None without one."""
    if metrics is None:
        return None
    from badgr_learning.train import headline
    try:
        return headline(metrics)
    except (KeyError, TypeError):
        return None


def ensemble_metadata(members, out_dir, caution):
    """model.json of the ensemble: the members' contract, `ensemble` N, `caution` K and `members`."""
    metas = [m for _, m in members]
    shared, own = _shared_config(metas)
    manifests = {m.get('dataset_manifest_sha256') for m in metas}
    meta = {k: metas[0][k] for k in CONTRACT_KEYS}
    meta.update({
        'format': metas[0]['format'], 'ensemble': len(members), 'caution': float(caution),
        'ensemble_outputs': 'mean of the members; collision_prob clamp(mean + caution * std, 0, 1) with the '
                            'sample std (n - 1) when caution > 0',
        'dataset_manifest_sha256': manifests.pop() if len(manifests) == 1 else None,
        'torch_version': torch.__version__,
        'created': datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds'),
        'config': shared,
        'members': [],
    })
    for (path, m), cfg in zip(members, own):
        d = os.path.dirname(os.path.abspath(path))
        meta['members'].append({
            'model': os.path.relpath(os.path.abspath(path), os.path.abspath(out_dir)),
            'model_sha256': sha256_file(path),
            'model_json_sha256': sha256_file(os.path.join(d, 'model.json')),
            'dataset_manifest_sha256': m.get('dataset_manifest_sha256'),
            'created': m.get('created'),
            'config': cfg,
            'metrics': _headline(read_json(os.path.join(d, 'metrics.json'))),
        })
    return meta


def member_outputs(modules, image, actions):
    """The reference: each member's outputs, and their mean / mean + K std computed in float64."""
    outs = [m(image, actions) for m in modules]
    return [torch.stack([o[i].double() for o in outs]) for i in range(3)]


def reference(stacked, caution):
    """Hand arithmetic of what Ensemble computes from the members' stacked outputs [M, ...] (float64)."""
    c, b, p = stacked
    m = c.shape[0]
    mean = c.sum(0) / m
    coll = mean
    if caution > 0:
        std = (((c - mean) ** 2).sum(0) / (m - 1)).sqrt()
        coll = (mean + caution * std).clamp(0.0, 1.0)
    return coll, b.sum(0) / m, p.sum(0) / m


def build_ensemble(sources, out_dir, caution=0.0, trace_n=64, check_tol=1e-5, force=False):
    """Write out_dir/model.pt (Ensemble of the members' model.pt, traced with N = trace_n and frozen),
    model.json and (when members have metrics.json) member_metrics.json. sources: --model arguments
    (member_paths). The saved file is loaded back plain and optimised for inference and checked against
    the members' own outputs (reference) for N = 1, 7 and trace_n; returns the max abs difference."""
    paths = [p for s in sources for p in member_paths(s)]
    members = read_members(paths)
    out_pt = os.path.join(out_dir, 'model.pt')
    for p, _ in members:
        if os.path.exists(out_pt) and os.path.samefile(p, out_pt):
            raise EnsembleError('--out %s holds member %s: write the ensemble elsewhere' % (out_dir, p))
    if os.path.exists(out_pt) and not force:
        raise EnsembleError('%s exists: another --out, or --force to replace it' % out_pt)
    meta0 = members[0][1]
    hh, ww, horizon = int(meta0['image_height']), int(meta0['image_width']), int(meta0['horizon'])
    low = torch.tensor(meta0['action_low'], dtype=torch.float32)
    high = torch.tensor(meta0['action_high'], dtype=torch.float32)
    planning_module.load_ops()
    modules = [torch.jit.load(p, map_location='cpu') for p, _ in members]
    g = torch.Generator().manual_seed(0)
    img = torch.randint(0, 256, (1, hh, ww, 3), dtype=torch.uint8, generator=g)

    def acts(n):
        return low + (high - low) * torch.rand(n, horizon, 2, generator=g)
    os.makedirs(out_dir, exist_ok=True)
    tmp_pt = os.path.join(out_dir, '.model.pt.tmp')
    with torch.no_grad(), warnings.catch_warnings():
        warnings.filterwarnings('ignore', category=torch.jit.TracerWarning)
        warnings.filterwarnings('ignore', category=DeprecationWarning, module=r'torch\.jit.*')
        ens = Ensemble(modules, caution)
        traced = torch.jit.trace(ens, (img, acts(trace_n)), check_trace=False)
        torch.jit.save(torch.jit.freeze(traced.eval()), tmp_pt)
        strip_debug_info(tmp_pt)
        worst = 0.0
        try:
            for loaded in (torch.jit.load(tmp_pt), load_for_inference(tmp_pt)):
                for n in (1, 7, trace_n):
                    a = acts(n)
                    for _ in range(2):  # the profiling executor specialises on the first runs
                        got = loaded(img, a)
                    ref = reference(member_outputs(modules, img, a), caution)
                    for x, y in zip(got, ref):
                        if x.shape != y.shape or x.dtype != torch.float32:
                            raise RuntimeError('ensemble output %s %s, the members give %s float32 (N=%d)'
                                               % (tuple(x.shape), x.dtype, tuple(y.shape), n))
                        worst = max(worst, float((x.double() - y).abs().max()))
            if worst > check_tol:
                raise RuntimeError('traced ensemble differs from its members by %.3g > %.1g'
                                   % (worst, check_tol))
        except BaseException:
            os.remove(tmp_pt)
            raise
    os.replace(tmp_pt, out_pt)
    write_json_atomic(os.path.join(out_dir, 'model.json'), ensemble_metadata(members, out_dir, caution),
                      sort_keys=True)
    metrics = [read_json(os.path.join(os.path.dirname(os.path.abspath(p)), 'metrics.json'))
               for p, _ in members]
    mm = os.path.join(out_dir, MEMBER_METRICS)
    if any(m is not None for m in metrics):
        write_json_atomic(mm, {'ensemble': len(members), 'members': [
            {'model_sha256': sha256_file(p), 'metrics': m} for (p, _), m in zip(members, metrics)]},
            sort_keys=True)
    elif os.path.exists(mm):
        os.remove(mm)
    return worst


def main(argv=None):
    ap = argparse.ArgumentParser(prog='ensemble', description=__doc__.splitlines()[0])
    ap.add_argument('--model', action='extend', nargs='+', required=True, metavar='RUN_OR_PT',
                    help='members: model.pt files (model.json beside), train output folders, or '
                         'train --seeds folders (every seed_<k>); 2 or more in all')
    ap.add_argument('--caution', type=float, default=0.0, metavar='K',
                    help='collision_prob = clamp(mean + K * std, 0, 1) over the members '
                         '(default 0: the mean)')
    ap.add_argument('--out', required=True, metavar='DIR', help='where model.pt and model.json go')
    ap.add_argument('--force', action='store_true', help='replace an existing DIR/model.pt')
    args = ap.parse_args(argv)
    try:
        worst = build_ensemble(args.model, args.out, caution=args.caution, force=args.force)
    except (EnsembleError, FileNotFoundError) as e:
        print('ensemble: error: %s' % e, file=sys.stderr)
        return 2
    meta = read_json(os.path.join(args.out, 'model.json'))
    shas = [m['model_sha256'] for m in meta['members']]
    if len(set(shas)) < len(shas):
        print('ensemble: warning: the same model.pt more than once (members %s): copies never disagree'
              % ', '.join(str(i + 1) for i, s in enumerate(shas) if shas.count(s) > 1), file=sys.stderr)
    print('ensemble: %d members, caution %g -> %s (traced vs members %.2g)'
          % (meta['ensemble'], meta['caution'], os.path.join(args.out, 'model.pt'), worst))
    return 0


if __name__ == '__main__':
    sys.exit(main())
