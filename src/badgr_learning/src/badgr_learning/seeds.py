"""Several training seeds of one config side by side (`train --seeds 0,1,2`): one process per seed with one
torch thread, each in OUT/seed_<k>/, resumable per seed (a finished seed is skipped, an interrupted one goes
on from its checkpoints/last.pt: weights, Adam state, RNG states), and OUT/seeds.json with each seed's
metrics and their mean and spread."""
import math
import os
import subprocess
import sys
import time

import numpy as np
import yaml

from badgr_learning.fileio import read_json, sha256_file, write_json_atomic

# Config keys that may differ between a seed's recorded run and a rerun without making it another run:
# steps (a rerun with more steps extends the run from its checkpoint) and the log's presentation.
_RESUMABLE_KEYS = ('steps', 'progress')
HEADS = ('loss', 'collision_auc', 'bumpy_auc', 'position_error_m')


def parse_seeds(text):
    """'0,1,2' -> [0, 1, 2]; each seed a non-negative integer, none twice."""
    try:
        seeds = [int(s) for s in str(text).split(',') if s.strip() != '']
    except ValueError:
        raise ValueError('--seeds %s: a comma-separated list of integers (e.g. 0,1,2)' % text)
    if not seeds or min(seeds) < 0 or len(set(seeds)) != len(seeds):
        raise ValueError('--seeds %s: one or more distinct non-negative integers' % text)
    return seeds


def seed_config(cfg, seed):
    """The config of one seed's process: the seed, one torch thread, no progress bar (its log is a file)."""
    return dict(cfg, seed=int(seed), threads=1, progress=False)


def seed_state(run_dir, cfg):
    """'done' (metrics.json of cfg's steps), 'resume' (a checkpoint of the same config) or 'new'. Raises
    ValueError where run_dir holds a run of another config, or one past cfg's steps."""
    recorded = _recorded_config(run_dir)
    if recorded is None:
        return 'new'
    differ = sorted(k for k in set(cfg) | set(recorded)
                    if k not in _RESUMABLE_KEYS and recorded.get(k) != cfg.get(k))
    if differ:
        raise ValueError('%s was trained with another config (%s): use another --out, or delete it'
                         % (run_dir, ', '.join('%s %r, now %r' % (k, recorded.get(k), cfg.get(k))
                                               for k in differ)))
    metrics = read_json(os.path.join(run_dir, 'metrics.json'))
    last = None if metrics is None else metrics.get('last_step', metrics.get('step'))
    if last is not None and os.path.exists(os.path.join(run_dir, 'model.pt')):
        if last == cfg['steps']:
            return 'done'
        if last > cfg['steps']:
            raise ValueError('%s was trained for %d steps, more than the %d asked for'
                             % (run_dir, last, cfg['steps']))
    if os.path.exists(os.path.join(run_dir, 'checkpoints', 'last.pt')):
        return 'resume'
    return 'new'


def _recorded_config(run_dir):
    p = os.path.join(run_dir, 'config.yaml')
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return yaml.safe_load(f)


def _command(data_dir, run_dir, cfg_path, init, resume):
    cmd = [sys.executable, '-m', 'badgr_learning.train', '--data', os.path.abspath(data_dir),
           '--out', run_dir, '--config', cfg_path]
    if init:
        cmd += ['--init', os.path.abspath(init)]
    if resume:
        cmd.append('--resume')
    return cmd


def _child_env():
    """One thread per process for torch, OpenMP and MKL; no torchrun ranks; this package importable."""
    env = {k: v for k, v in os.environ.items() if k not in ('WORLD_SIZE', 'RANK', 'LOCAL_RANK')}
    env.update(OMP_NUM_THREADS='1', MKL_NUM_THREADS='1')
    src = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env['PYTHONPATH'] = os.pathsep.join([src] + [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p])
    return env


def train_seeds(data_dir, out_dir, cfg, seeds, init=None, jobs=None, log=None):
    """Trains each seed of `seeds` with `cfg` in out_dir/seed_<k>/ (at most `jobs` processes at once:
    default one per core), writes out_dir/seeds.json and returns it. A failed seed is named with its log
    (seed_<k>/train.log) and does not stop the others."""
    if int(os.environ.get('WORLD_SIZE', '1')) > 1:
        raise RuntimeError('--seeds runs its own processes: start it without torchrun')
    log = log or (lambda msg: print('train: %s' % msg, file=sys.stderr, flush=True))
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(seeds)))
    todo, results = [], {}
    for seed in seeds:
        run_dir = os.path.join(os.path.abspath(out_dir), 'seed_%d' % seed)
        scfg = seed_config(cfg, seed)
        state = seed_state(run_dir, scfg)
        if state == 'done':
            log('seed %d: finished before, skipped' % seed)
            results[seed] = 'skipped'
            continue
        os.makedirs(run_dir, exist_ok=True)
        cfg_path = os.path.join(run_dir, 'seed_config.yaml')
        with open(cfg_path, 'w') as f:
            yaml.safe_dump(scfg, f, sort_keys=True)
        todo.append((seed, run_dir, _command(data_dir, run_dir, cfg_path, init, state == 'resume'), state))
    if todo and cfg.get('preload_images', True):   # each process side by side holds its own images
        from badgr_learning.dataset import check_preload, dataset_files
        check_preload(dataset_files(data_dir), processes=min(jobs, len(todo)))
    results.update(_run_all(todo, jobs, log))
    summary = summarise(out_dir, seeds, results)
    write_json_atomic(os.path.join(out_dir, 'seeds.json'), summary, sort_keys=True)
    return summary


def _run_all(todo, jobs, log):
    """Runs the (seed, run_dir, cmd, state) processes, `jobs` at a time; {seed: 'trained' | 'failed'}."""
    env, running, results = _child_env(), [], {}
    pending = list(todo)
    while pending or running:
        while pending and len(running) < jobs:
            seed, run_dir, cmd, state = pending.pop(0)
            log_path = os.path.join(run_dir, 'train.log')
            logf = open(log_path, 'a')
            log('seed %d: %s (log: %s)' % (seed, 'resuming' if state == 'resume' else 'starting', log_path))
            proc = subprocess.Popen(cmd, stdout=logf, stderr=subprocess.STDOUT, env=env)
            running.append((seed, run_dir, proc, logf, time.time()))
        seed, run_dir, proc, logf, t0 = _next_finished(running)
        rc = proc.returncode
        logf.close()
        results[seed] = 'trained' if rc == 0 else 'failed'
        outcome = 'done' if rc == 0 else 'FAILED (exit %d, see %s)' % (rc, os.path.join(run_dir, 'train.log'))
        log('seed %d: %s in %.0f s' % (seed, outcome, time.time() - t0))
    return results


def _next_finished(running):
    """Removes and returns the first entry of `running` whose process has exited (waits for one)."""
    while True:
        for i, entry in enumerate(running):
            try:
                entry[2].wait(timeout=0.5 / len(running))
            except subprocess.TimeoutExpired:
                continue
            return running.pop(i)


def summarise(out_dir, seeds, results):
    """seeds.json: per seed its status, step, headline metrics and model sha256; over the finished seeds
    each metric's mean, sample standard deviation (n - 1), min and max."""
    from badgr_learning.train import headline
    per_seed = []
    for seed in seeds:
        run_dir = os.path.join(out_dir, 'seed_%d' % seed)
        entry = {'seed': seed, 'status': results.get(seed, 'failed'), 'run_dir': 'seed_%d' % seed}
        m = read_json(os.path.join(run_dir, 'metrics.json')) if entry['status'] != 'failed' else None
        if m is not None:
            entry.update(headline(m))
            entry['model_sha256'] = sha256_file(os.path.join(run_dir, 'model.pt'))
        per_seed.append(entry)
    done = [e for e in per_seed if e['status'] != 'failed']
    spread = {}
    for k in HEADS:
        vals = np.array([e[k] for e in done if e.get(k) is not None and not math.isnan(e[k])], np.float64)
        spread[k] = {'mean': float(vals.mean()) if len(vals) else float('nan'),
                     'std': float(vals.std(ddof=1)) if len(vals) > 1 else float('nan'),
                     'min': float(vals.min()) if len(vals) else float('nan'),
                     'max': float(vals.max()) if len(vals) else float('nan'), 'n': int(len(vals))}
    return {'seeds': per_seed, 'spread': spread, 'failed': [e['seed'] for e in per_seed
                                                            if e['status'] == 'failed'],
            'mean': dict({k: spread[k]['mean'] for k in HEADS}, seeds=[e['seed'] for e in done])}
