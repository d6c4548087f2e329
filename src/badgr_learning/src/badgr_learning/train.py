"""Training (Algorithm 1, line 15): Adam on the multi-head loss over H-step windows, holdout by bag.

One entry point for one CPU, one GPU, or data-parallel under torchrun (DDP; gloo on CPU, nccl on GPU):
the process group is set up when torchrun's WORLD_SIZE > 1, with no change to the command otherwise.
Rank 0 evaluates, logs (CSV, TensorBoard), checkpoints and exports model.pt + model.json at the end.
`--seeds 0,1,2` trains several seeds side by side instead (badgr_learning.seeds).
"""

import argparse
import copy
import json
import math
import os
import random
import sys
import time

import numpy as np
import torch

from badgr_learning import camera as C
from badgr_learning.camera import dataset_camera
from badgr_learning.cpu import require_native_bf16
from badgr_learning.dataset import (BalancedCollisionSampler, HeadBalancedSampler, WindowDataset,
                                    check_preload, dataset_files, split_by_bag)
from badgr_learning.fileio import read_json
from badgr_learning.model import BadgrModel, export_torchscript, l2_kernels, losses
from badgr_learning.profile import default_action_limits
from badgr_learning.runlog import Checkpoints, RunLog
from badgr_learning.settings import ExportSettings

# The defaults; config/train.yaml holds the same values (a test checks they agree). The image size and
# action limits are None here: load_config fills them from export's settings and the robot profile.
DEFAULTS = {
    'seed': 0,                      # seeds python, numpy and torch (per rank: seed + rank)
    'device': 'auto',               # auto (cuda if present) | cpu | cuda
    'threads': 1,                   # torch intra-op threads per process (1: one CPU); 0 = torch's default
    'horizon': 8,                   # H: actions / predicted steps per window
    'dt': 0.25,                     # seconds per step (must match the dataset's rate)
    'image_height': None,           # model input [px] (must match the dataset); None: the size export
    'image_width': None,            # stores (badgr_learning.settings.ExportSettings)
    'action_low': None,             # linear [m/s], angular [rad/s]; None: the limits of the default
    'action_high': None,            # robot's profile (badgr_learning.profile.default_action_limits)
    'batch_size': 32,               # per process
    'lr': 1.0e-4,                   # Adam learning rate
    'steps': 20000,                 # optimiser steps (the original code ran 2e5 on a GPU)
    'loss_weights': {'collision': 2.0, 'bumpy': 1.0, 'position': 1.0},
    'bumpy_pos_weight': 0.2,        # weighted cross-entropy for bumpy (ORIGINAL_CODE.md)
    'l2_kernel': 1.0e-2,            # 0.5 * l2 * sum(w^2) over kernels, added to the loss
    'balance_collision': True,      # 50/50 windows with / without a collision label
    'balance_bumpy': False,         # true: half the draws train the bumpy head alone, 50/50 all-bumpy
                                    # windows against the rest (the original code's bumpy network); the
                                    # other half collision and position (dataset.HeadBalancedSampler)
    'mirror_prob': 0.0,             # training windows mirrored left <-> right (image flipped, yaw rate and
                                    # lateral position negated) with this probability; 0: none, as the
                                    # original code
    'bf16_autocast': False,         # forward and losses under torch.autocast(bfloat16) on the training
                                    # device; weights, gradients, Adam and the holdout evaluation stay
                                    # fp32. On a CPU only where it has AVX512-BF16 / AMX (refused where
                                    # bf16 would be emulated: badgr_learning.cpu)
    'holdout_fraction': 0.1,        # fraction of bags held out (at least one when there are 2+)
    'holdout_bags': [],             # or named bags (stems or shell patterns); wins over the fraction
    'eval_every': 1000,             # steps between holdout evaluations
    'eval_max_windows': 4096,       # holdout windows evaluated (evenly spaced subset beyond this)
    'checkpoint_every': 1000,       # steps between checkpoints (last.pt)
    'keep_best': False,             # export the weights of the lowest holdout loss (checkpoints/best.pt)
    'log_every': 50,                # steps between CSV / TensorBoard rows
    'num_workers': 0,               # DataLoader workers per process
    'preload_images': True,         # load all images into memory (else read from HDF5 per item)
    'progress': True,               # tqdm bar on rank 0
}


def load_config(path=None, overrides=None):
    """The defaults updated by the YAML file(s) at `path` (one path or a list, later files win) and then by
    `overrides`."""
    cfg = copy.deepcopy(DEFAULTS)
    layers = []
    paths = [path] if isinstance(path, str) else list(path or [])
    for p in paths:
        import yaml
        with open(p) as f:
            upd = yaml.safe_load(f) or {}
        if not isinstance(upd, dict):
            raise ValueError('%s: a config must be a mapping' % p)
        layers.append(upd)
    layers.append(overrides or {})
    for upd in layers:
        unknown = set(upd) - set(DEFAULTS)
        if unknown:
            raise ValueError('unknown config keys: %s' % sorted(unknown))
        for k, v in upd.items():
            if k == 'loss_weights':
                bad = set(v) - set(DEFAULTS['loss_weights'])
                if bad:
                    raise ValueError('unknown loss weights: %s' % sorted(bad))
                cfg[k].update(v)
            else:
                cfg[k] = v
    _fill_model_defaults(cfg)
    if cfg['batch_size'] < 1 or cfg['steps'] < 0 or cfg['horizon'] < 1 or not cfg['lr'] > 0:
        raise ValueError('batch_size, horizon must be >= 1, steps >= 0, lr > 0')
    if cfg['device'] not in ('auto', 'cpu', 'cuda'):
        raise ValueError('device must be auto, cpu or cuda')
    return cfg


def _fill_model_defaults(cfg):
    """The image size and action limits a config leaves None, from their one source each: the size export
    stores and the default robot profile's limits (so model.json records the values trained with)."""
    if cfg['image_height'] is None or cfg['image_width'] is None:
        export = ExportSettings()
        for k in ('image_height', 'image_width'):
            cfg[k] = getattr(export, k) if cfg[k] is None else cfg[k]
    if cfg['action_low'] is None or cfg['action_high'] is None:
        for k, limits in zip(('action_low', 'action_high'), default_action_limits()):
            cfg[k] = list(limits) if cfg[k] is None else cfg[k]


def auc(scores, labels):
    """Area under the ROC curve (Mann-Whitney, ties averaged); NaN if one class is absent."""
    from scipy.stats import rankdata
    scores, labels = np.asarray(scores, np.float64), np.asarray(labels, bool)
    npos, nneg = int(labels.sum()), int((~labels).sum())
    if npos == 0 or nneg == 0:
        return float('nan')
    r = rankdata(scores)
    return float((r[labels].sum() - npos * (npos + 1) / 2) / (npos * nneg))


def _binary_metrics(prob, label):
    label = label.astype(bool)
    pos_rate = float(label.mean()) if len(label) else float('nan')
    const = max(pos_rate, 1 - pos_rate) if len(label) else float('nan')
    pred = prob > 0.5
    tpr = float(pred[label].mean()) if label.any() else float('nan')
    tnr = float((~pred[~label]).mean()) if (~label).any() else float('nan')
    return {'n': int(len(label)), 'positive_rate': pos_rate, 'accuracy': float((pred == label).mean()),
            'balanced_accuracy': float(np.nanmean([tpr, tnr])), 'auc': auc(prob, label),
            'constant_accuracy': const, 'constant_auc': 0.5}


def unicycle(actions, dt):
    """Dead-reckoned positions [N, H, 2] from commands [N, H, 2] (the position baseline)."""
    n, h, _ = actions.shape
    x = np.zeros(n)
    y = np.zeros(n)
    th = np.zeros(n)
    out = np.zeros((n, h, 2))
    for i in range(h):
        v, w = actions[:, i, 0], actions[:, i, 1]
        x = x + v * np.cos(th) * dt
        y = y + v * np.sin(th) * dt
        th = th + w * dt
        out[:, i] = np.stack([x, y], 1)
    return out


@torch.no_grad()
def evaluate(model, ds, cfg, device, seed=12345):
    """Holdout metrics on windows of ds (a deterministic subset, fixed random fill after done)."""
    model.eval()
    n = len(ds)
    idx = np.arange(n) if n <= cfg['eval_max_windows'] else \
        np.linspace(0, n - 1, cfg['eval_max_windows']).round().astype(np.int64)
    rng = np.random.default_rng(seed)
    cols = {k: [] for k in ('pc', 'lc', 'mc', 'pb', 'lb', 'mb', 'pp', 'lp', 'mp', 'act')}
    tot = {'loss': 0.0, 'collision': 0.0, 'bumpy': 0.0, 'position': 0.0}
    bs = 256
    nb = 0
    for s in range(0, len(idx), bs):
        ws = [ds.window(int(t), rng.random((ds.horizon, 2))) for t in idx[s:s + bs]]
        batch = {k: torch.from_numpy(np.stack([w[k] for w in ws])).to(device) for k in ws[0]}
        batch['image'] = torch.from_numpy(np.stack([ds._image(int(t)) for t in idx[s:s + bs]])).to(device)
        out = model(batch['image'], batch['actions'])
        loss, parts = losses(out, batch, cfg['loss_weights'], cfg['bumpy_pos_weight'])
        tot['loss'] += float(loss)
        for k, v in parts.items():
            tot[k] += float(v)
        nb += 1
        cols['pc'].append(torch.sigmoid(out[0]).cpu().numpy())
        cols['pb'].append(torch.sigmoid(out[1]).cpu().numpy())
        cols['pp'].append(out[2].cpu().numpy())
        for a, b in (('lc', 'collision'), ('mc', 'collision_mask'), ('lb', 'bumpy'), ('mb', 'bumpy_mask'),
                     ('lp', 'position'), ('mp', 'position_mask'), ('act', 'actions')):
            cols[a].append(batch[b].cpu().numpy())
    model.train()
    c = {k: np.concatenate(v) for k, v in cols.items()}
    mc, mb, mp = c['mc'] > 0.5, c['mb'] > 0.5, c['mp'] > 0.5
    err = np.linalg.norm(c['pp'] - c['lp'], axis=-1)
    base = np.linalg.norm(unicycle(c['act'], cfg['dt']) - c['lp'], axis=-1)
    last = mp[:, -1]
    return {
        'windows': int(len(idx)),
        'loss': tot['loss'] / max(nb, 1),
        'loss_parts': {k: tot[k] / max(nb, 1) for k in ('collision', 'bumpy', 'position')},
        'collision': _binary_metrics(c['pc'][mc], c['lc'][mc]),
        'bumpy': _binary_metrics(c['pb'][mb], c['lb'][mb]),
        'position': {'n': int(mp.sum()),
                     'mean_error_m': float(err[mp].mean()) if mp.any() else float('nan'),
                     'final_step_error_m': float(err[last, -1].mean()) if last.any() else float('nan'),
                     'dead_reckoning_mean_error_m': float(base[mp].mean()) if mp.any() else float('nan'),
                     'dead_reckoning_final_step_error_m':
                         float(base[last, -1].mean()) if last.any() else float('nan')},
    }


def _ddp_env():
    ws = int(os.environ.get('WORLD_SIZE', '1'))
    return ws, int(os.environ.get('RANK', '0')), int(os.environ.get('LOCAL_RANK', '0'))


def init_camera(init):
    """The camera of an --init model: its model.json's (beside model.pt / model_state.pt, or in the run dir
    above checkpoints/), pinhole for a model.json without one; None when no model.json is found."""
    d = init if os.path.isdir(init) else (os.path.dirname(init) or '.')
    up = os.path.abspath(d)
    dirs = [d] + ([os.path.dirname(up)] if os.path.basename(up) == 'checkpoints' else [])
    for cand in dirs:
        p = os.path.join(cand, 'model.json')
        if os.path.exists(p):
            with open(p) as f:
                meta = json.load(f)
            return C.normalise(meta['camera'], '%s: camera' % p) if meta.get('camera') else dict(C.PINHOLE)
    return None


def check_init_camera(init, cam):
    """ValueError when the --init model saw another camera than the dataset's (a fine-tune would mix them)."""
    got = init_camera(init)
    if got is not None and not C.same(got, cam):
        raise ValueError('--init %s: the model was trained on the %s camera, the dataset is %s: fine-tuning '
                         'across cameras mixes two lenses in one model'
                         % (init, C.describe(got), C.describe(cam)))


def load_init_weights(model, init):
    """--init: a run dir, model.pt (model_state.pt beside it), a model_state.pt or a checkpoint."""
    path = init
    if os.path.isdir(path):
        path = os.path.join(path, 'model_state.pt')
    elif path.endswith('model.pt'):
        path = os.path.join(os.path.dirname(path) or '.', 'model_state.pt')
    if not os.path.exists(path):
        meta_path = os.path.join(os.path.dirname(path) or '.', 'model.json')
        meta = read_json(meta_path) if os.path.exists(meta_path) else {}
        if 'ensemble' in meta:
            raise FileNotFoundError('--init %s: an ensemble of %d models (model.json members) has no weights '
                                    'of its own to fine-tune: fine-tune a member (its run dir or model.pt)'
                                    % (init, meta['ensemble']))
        raise FileNotFoundError('--init %s: no weights at %s (model_state.pt is written beside model.pt)'
                                % (init, path))
    state = torch.load(path, map_location='cpu', weights_only=True)
    if 'model' in state and isinstance(state['model'], dict):
        state = state['model']
    model.load_state_dict(state)


def _manifest_sha(data_dir):
    import hashlib
    p = os.path.join(data_dir, 'manifest.json')
    if not os.path.exists(p):
        return None
    with open(p, 'rb') as f:
        return hashlib.sha256(f.read()).hexdigest()


def train(data_dir, out_dir, cfg, init=None, resume=False):
    """Train; returns the final holdout metrics (rank 0) or None (other ranks)."""
    threads = torch.get_num_threads()
    # Flush denormal floats to zero on CPU: after ~2000 steps on real data some weights / Adam moments
    # become denormal and a CPU step got 7x slower (0.23 -> 1.67 s, batch 32, 1 thread; 0.32 s flushed).
    np.finfo(np.float32), np.finfo(np.float64)  # cached before flushing (else numpy warns "smallest
    flushed = torch.set_flush_denormal(True)    # subnormal ... is zero" on its first finfo call)
    try:
        return _train(data_dir, out_dir, cfg, init, resume)
    finally:
        torch.set_num_threads(threads)  # a caller in the same process keeps its own setting
        if flushed:
            torch.set_flush_denormal(False)  # torch's default


def _train(data_dir, out_dir, cfg, init, resume):
    """The training run: set up, the optimisation loop, and (rank 0) the final metrics and export."""
    import torch.distributed as dist
    rt = _runtime(cfg)
    files = dataset_files(data_dir)
    train_files, hold_files = split_by_bag(files, cfg['holdout_fraction'], cfg['holdout_bags'], cfg['seed'])
    # one camera per model (ValueError naming each camera and a file of it); model.json records it
    cam = dataset_camera(data_dir, files)
    if cfg['preload_images']:
        check_preload(train_files + hold_files)    # a clear refusal, not the OOM killer
    kw = dict(horizon=cfg['horizon'], action_low=cfg['action_low'], action_high=cfg['action_high'],
              preload_images=cfg['preload_images'])
    ds = WindowDataset(train_files, mirror_prob=cfg['mirror_prob'], **kw)
    _check_dataset(ds, cfg)
    hold = WindowDataset(hold_files, **kw) if hold_files else None   # holdout as recorded, never mirrored
    model = BadgrModel.from_config(cfg)
    if init:
        check_init_camera(init, cam)
        load_init_weights(model, init)
    model.to(rt['device'])
    opt = torch.optim.Adam(model.parameters(), lr=cfg['lr'])
    ckpt = Checkpoints(out_dir)
    step = ckpt.restore(model, opt, rt['device']) if resume else 0
    log = None
    if rt['main']:
        os.makedirs(ckpt.dir, exist_ok=True)
        log = RunLog(out_dir, cfg, step, resume, progress=cfg['progress'])
    judge = _HoldoutJudge(model, hold, cfg, rt['device'], ckpt, log)
    step = _optimise(model, opt, ds, cfg, rt, step, log, judge, ckpt)
    result = None
    if rt['main']:
        ckpt.save_last(model, opt, step, cfg)
        result = _final_metrics(model, ds, hold, cfg, rt['device'], step, judge, ckpt)
        result['train_files'] = [os.path.basename(f) for f in train_files]
        result['holdout_files'] = [os.path.basename(f) for f in hold_files]
        with open(os.path.join(out_dir, 'metrics.json'), 'w') as f:
            json.dump(result, f, indent=1, sort_keys=True, default=float)
            f.write('\n')
        log.close()
        torch.save(model.state_dict(), os.path.join(out_dir, 'model_state.pt'))
        export_torchscript(copy.deepcopy(model).cpu(), out_dir, config=cfg,
                           manifest_sha256=_manifest_sha(data_dir), dt=cfg['dt'], camera=cam)
    if rt['world'] > 1:
        dist.barrier()
        dist.destroy_process_group()
    return result


def _runtime(cfg):
    """The process group (under torchrun), the device, torch's threads and the seeds of this rank."""
    import torch.distributed as dist
    world, rank, local_rank = _ddp_env()
    use_cuda = cfg['device'] == 'cuda' or (cfg['device'] == 'auto' and torch.cuda.is_available())
    if cfg['device'] == 'cuda' and not torch.cuda.is_available():
        raise RuntimeError('device cuda requested but no GPU is available')
    if world > 1:
        dist.init_process_group('nccl' if use_cuda else 'gloo')
    device = torch.device('cuda', local_rank % max(torch.cuda.device_count(), 1)) if use_cuda \
        else torch.device('cpu')
    if cfg['bf16_autocast'] and device.type == 'cpu':
        require_native_bf16()
    if cfg['threads']:
        torch.set_num_threads(int(cfg['threads']))
    seed = int(cfg['seed']) + rank
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    return {'world': world, 'rank': rank, 'device': device, 'main': rank == 0}


class _HoldoutJudge:
    """Holdout metrics at a step (once per step), offered to the checkpointer's best and logged."""

    def __init__(self, model, hold, cfg, device, ckpt, log):
        self.model, self.hold, self.cfg, self.device = model, hold, cfg, device
        self.ckpt, self.log = ckpt, log
        self.step, self.metrics = None, None

    def __call__(self, step):
        if self.step != step:
            m = evaluate(self.model, self.hold, self.cfg, self.device)
            self.ckpt.offer_best(self.model, step, m['loss'])
            self.log.holdout(step, m)
            self.step, self.metrics = step, m
        return self.metrics


def _optimise(model, opt, ds, cfg, rt, step, log, judge, ckpt):
    """Adam steps from `step` to cfg['steps'] over collision-balanced epochs; rank 0 logs a train row every
    log_every steps, judges the holdout every eval_every and checkpoints every checkpoint_every. Returns
    the last step."""
    world = rt['world']
    net = torch.nn.parallel.DistributedDataParallel(model) if world > 1 else model
    steps_per_epoch = max(1, min(len(ds), 100000) // cfg['batch_size'])
    labels = ds.has_collision if cfg['balance_collision'] else np.zeros(len(ds), bool)
    if cfg['balance_bumpy']:
        sampler = HeadBalancedSampler(labels, ds.all_bumpy, steps_per_epoch * cfg['batch_size'],
                                      seed=cfg['seed'], rank=rt['rank'])
    else:
        sampler = BalancedCollisionSampler(labels, steps_per_epoch * cfg['batch_size'], seed=cfg['seed'],
                                           rank=rt['rank'])
    loader = torch.utils.data.DataLoader(ds, batch_size=cfg['batch_size'], sampler=sampler,
                                         num_workers=cfg['num_workers'], drop_last=True,
                                         persistent_workers=cfg['num_workers'] > 0)
    epoch = step // steps_per_epoch
    heads = ('loss', 'collision', 'bumpy', 'position')
    acc, nacc, samples, t_log = dict.fromkeys(heads, 0.0), 0, 0, time.time()
    model.train()
    bf16 = bool(cfg['bf16_autocast'])
    start = (step % steps_per_epoch) * cfg['batch_size']  # a resumed run continues its epoch's draws
    while step < cfg['steps']:
        sampler.set_epoch(epoch, start)
        start = 0
        for batch in loader:
            if step >= cfg['steps']:
                break
            batch = {k: v.to(rt['device'], non_blocking=True) for k, v in batch.items()}
            with torch.autocast(rt['device'].type, dtype=torch.bfloat16, enabled=bf16):
                out = net(batch['image'], batch['actions'])
            loss, parts = losses(tuple(o.float() for o in out), batch, cfg['loss_weights'],
                                 cfg['bumpy_pos_weight'])
            total = loss + cfg['l2_kernel'] * l2_kernels(model) if cfg['l2_kernel'] else loss
            opt.zero_grad(set_to_none=True)
            total.backward()
            opt.step()
            step += 1
            samples += cfg['batch_size'] * world
            acc['loss'] += float(loss.detach())
            for k, v in parts.items():
                acc[k] += float(v)
            nacc += 1
            if not rt['main']:
                continue
            log.tick()
            if step % cfg['log_every'] == 0 or step == cfg['steps']:
                now = time.time()
                log.train(step, {k: v / nacc for k, v in acc.items()}, samples / max(now - t_log, 1e-9))
                acc, nacc, samples, t_log = dict.fromkeys(acc, 0.0), 0, 0, now
            if judge.hold is not None and step % cfg['eval_every'] == 0:
                judge(step)
            if step % cfg['checkpoint_every'] == 0:
                ckpt.save_last(model, opt, step, cfg)
        epoch += 1
    return step


def _final_metrics(model, ds, hold, cfg, device, step, judge, ckpt):
    """metrics.json's content: the holdout metrics of the exported weights (the best step's with keep_best,
    which then stay loaded in model), or the training windows' when there is no holdout bag."""
    exported_step = ckpt.best_step if cfg['keep_best'] and ckpt.best_step is not None else step
    if hold is None:
        final = evaluate(model, ds, cfg, device)
        final['split'] = 'train (no holdout bag: a single dataset file)'
        final['step'] = exported_step
        return final
    last = judge(step)
    final = dict(last, split='holdout', last_step=step, last_step_loss=last['loss'])
    if exported_step != step:
        ckpt.load_best(model, device)
        final = evaluate(model, hold, cfg, device)
        final.update(split='holdout', last_step=step, last_step_loss=last['loss'])
    final['best_step'] = ckpt.best_step
    final['step'] = exported_step
    return final


def _check_dataset(ds, cfg):
    import h5py
    with h5py.File(ds.files[0], 'r') as f:
        dt = float(f.attrs['dt'])
        shape = f['image'].shape[1:3]
    if abs(dt - cfg['dt']) > 1e-9:
        raise ValueError('dataset dt %.4g s != config dt %.4g s' % (dt, cfg['dt']))
    if tuple(shape) != (cfg['image_height'], cfg['image_width']):
        raise ValueError('dataset images %s != config %dx%d'
                         % (shape, cfg['image_height'], cfg['image_width']))


def headline(m):
    """The one-line summary of a run's metrics (metrics.json): step, split, loss and each head's figure."""
    return {'step': m['step'], 'split': m['split'], 'loss': m['loss'], 'collision_auc': m['collision']['auc'],
            'bumpy_auc': m['bumpy']['auc'], 'position_error_m': m['position']['mean_error_m']}


def _nan_as_null(x):
    return None if isinstance(x, float) and math.isnan(x) else x


def main(argv=None):
    ap = argparse.ArgumentParser(prog='train', description='Train the BADGR predictive model.')
    ap.add_argument('--data', required=True, metavar='DIR', help='dataset directory (export output)')
    ap.add_argument('--out', required=True, metavar='RUN_DIR', help='run directory')
    ap.add_argument('--init', metavar='MODEL',
                    help='fine-tune from a model (run dir, model.pt or checkpoint)')
    ap.add_argument('--config', metavar='YAML', action='append',
                    help='overrides of the defaults (train.DEFAULTS, mirrored in config/train.yaml; '
                         'repeatable: later files win)')
    ap.add_argument('--resume', action='store_true', help='resume from RUN_DIR/checkpoints/last.pt')
    ap.add_argument('--steps', type=int, help='override the number of steps')
    ap.add_argument('--seeds', metavar='LIST',
                    help='train these seeds side by side (e.g. 0,1,2), one process and one torch thread '
                         'each, in RUN_DIR/seed_<k>/; a rerun skips finished seeds and resumes interrupted '
                         'ones; RUN_DIR/seeds.json summarises their metrics')
    ap.add_argument('--jobs', type=int, default=0,
                    help='with --seeds: seeds trained at once (default: one per core, at most one per seed)')
    args = ap.parse_args(argv)
    try:
        cfg = load_config(args.config, {'steps': args.steps} if args.steps is not None else None)
        os.makedirs(args.out, exist_ok=True)
        if args.seeds is not None:
            from badgr_learning import seeds
            cam = dataset_camera(args.data, dataset_files(args.data))   # refused once here, not per seed
            if args.init:
                check_init_camera(args.init, cam)
            summary = seeds.train_seeds(args.data, args.out, cfg, seeds.parse_seeds(args.seeds),
                                        init=args.init, jobs=args.jobs or None)
            print(json.dumps(summary['mean'], default=_nan_as_null))
            return 0 if not summary['failed'] else 1
        m = train(args.data, args.out, cfg, init=args.init, resume=args.resume)
    except (ValueError, FileNotFoundError, RuntimeError) as e:
        print('train: error: %s' % e, file=sys.stderr)
        return 2
    if m is not None:
        print(json.dumps(headline(m), default=_nan_as_null))
    return 0


if __name__ == '__main__':
    sys.exit(main())
