#!/usr/bin/env python3
"""Training throughput of badgr_learning.train (windows per second), on CPU and on a GPU if present.

    python bench/train.py [--steps 120] [--batch 32]

Writes a synthetic dataset (2 files x 1000 steps of random images of the training config's size, commands
uniform in its action limits, an episode every 50 steps ending in a collision) and runs the real training
loop (DataLoader over H = 8 windows, 50/50 sampler, model, losses, L2, Adam) for --steps steps per run.
A run's rate is the median of its logged rates after the first 20 steps (warm-up). In one process, one
after the other: samples_per_s_1t (1 torch thread, the training default; also samples_per_s),
samples_per_s_2t (2 threads), and samples_per_s_2x1t: `train --seeds 0,1` (two 1-thread processes side
by side), the sum of the two seeds' rates; samples_per_s_1t_lazy (1 thread, preload_images false: each
image read from its HDF5 file when drawn, as the general model trains) and lazy_over_preloaded. --runs picks
some of them (1t,2t,2x1t,lazy). bf16_autocast is run (bf16_samples_per_s, bf16_over_fp32) only
where the CPU has AVX512-BF16 / AMX (cpu_native_bf16); elsewhere train refuses it and the JSON says why
(bf16). Last line: one JSON object.
"""

import argparse
import csv
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'badgr_learning', 'src'))

import torch  # noqa: E402

from badgr_learning import schema  # noqa: E402
from badgr_learning import seeds as S  # noqa: E402
from badgr_learning import train as T  # noqa: E402
from badgr_learning.cpu import NATIVE_BF16_FLAGS, native_bf16  # noqa: E402


def make_dataset(d, files=2, steps=1000):
    """Random images of the training config's size, commands uniform in its action limits."""
    import h5py
    cfg = T.load_config()
    rng = np.random.default_rng(0)
    os.makedirs(d, exist_ok=True)
    (lin_lo, ang_lo), (lin_hi, ang_hi) = cfg['action_low'], cfg['action_high']
    for i in range(files):
        ep = np.arange(steps) // 50
        stamp = np.arange(steps) * 0.25
        bumpy = rng.random(steps) < 0.3
        commands = np.stack([rng.uniform(lin_lo, lin_hi, steps), rng.uniform(ang_lo, ang_hi, steps)], 1)
        arrays = {'commands': commands.astype(np.float32),
                  'collision': np.r_[ep[1:] != ep[:-1], True], 'bumpy': bumpy,
                  'bumpiness': bumpy.astype(np.float32),
                  'position': np.stack([np.arange(steps) * 0.25, np.zeros(steps)], 1), 'yaw': np.zeros(steps),
                  'gps': np.full((steps, 3), np.nan), 'heading': np.full(steps, np.nan), 'stamp': stamp,
                  'image_stamp': stamp, 'step_index': np.arange(steps, dtype=np.int32),
                  'episode': ep.astype(np.int32), 'done': np.r_[ep[1:] != ep[:-1], True]}
        with h5py.File(os.path.join(d, 'f%d.h5' % i), 'w') as f:
            images = rng.integers(0, 256, (steps, cfg['image_height'], cfg['image_width'], 3), dtype=np.uint8)
            schema.write(f, images, arrays, {'dt': 0.25, 'rate_hz': 4.0})


def bench_config(device, steps, batch, threads, bf16=False, lazy=False):
    return T.load_config(overrides={'steps': steps, 'batch_size': batch, 'device': device, 'log_every': 10,
                                    'eval_every': 10 ** 9, 'checkpoint_every': 10 ** 9, 'progress': False,
                                    'threads': threads, 'holdout_fraction': 0.5, 'bf16_autocast': bf16,
                                    'preload_images': not lazy})


def median_rate(run_dir):
    """The median of a run's logged training rates after the first 20 steps."""
    rows = [r for r in csv.DictReader(open(os.path.join(run_dir, 'log.csv'))) if r['split'] == 'train']
    return statistics.median(float(r['samples_per_s']) for r in rows if int(r['step']) > 20)


def run(data, out, device, steps, batch, threads, bf16=False, lazy=False):
    t = time.time()
    T.train(data, out, bench_config(device, steps, batch, threads, bf16, lazy))
    return {'samples_per_s': round(median_rate(out), 1), 'steps': steps, 'batch_size': batch,
            'threads': threads, 'run_wall_s': round(time.time() - t, 1)}


def run_seeds(data, out, steps, batch, seeds=(0, 1)):
    """`train --seeds`: one 1-thread process per seed, all at once; the seeds' rates summed."""
    t = time.time()
    summary = S.train_seeds(data, out, bench_config('cpu', steps, batch, 1), list(seeds), jobs=len(seeds),
                            log=lambda msg: None)
    if summary['failed']:
        raise RuntimeError('bench train --seeds: seeds %s failed (logs in %s)' % (summary['failed'], out))
    rates = [median_rate(os.path.join(out, 'seed_%d' % k)) for k in seeds]
    return {'samples_per_s': round(sum(rates), 1), 'per_seed': [round(r, 1) for r in rates],
            'steps': steps, 'batch_size': batch, 'run_wall_s': round(time.time() - t, 1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--steps', type=int, default=120)
    ap.add_argument('--batch', type=int, default=32)
    ap.add_argument('--runs', default='1t,2t,2x1t,lazy', help='which runs (default: all of 1t,2t,2x1t,lazy)')
    args = ap.parse_args()
    runs = set(args.runs.split(','))
    if not runs <= {'1t', '2t', '2x1t', 'lazy'}:
        ap.error('--runs: a comma-separated subset of 1t,2t,2x1t,lazy')
    tmp = tempfile.mkdtemp(prefix='badgr-bench-train-')
    try:
        data = os.path.join(tmp, 'data')
        make_dataset(data)
        result = {'bench': 'train', 'torch': torch.__version__, 'cpus': os.cpu_count(),
                  'load_average_1min_start': round(os.getloadavg()[0], 2)}
        for threads in (1, 2):
            if '%dt' % threads not in runs:
                continue
            r = run(data, os.path.join(tmp, 'cpu_%dt' % threads), 'cpu', args.steps, args.batch, threads)
            result['cpu_%dt' % threads] = r
            result['samples_per_s_%dt' % threads] = r['samples_per_s']
        if '1t' in runs:
            result['samples_per_s'] = result['samples_per_s_1t']
        if 'lazy' in runs:
            r = run(data, os.path.join(tmp, 'cpu_1t_lazy'), 'cpu', args.steps, args.batch, 1, lazy=True)
            result['cpu_1t_lazy'] = r
            result['samples_per_s_1t_lazy'] = r['samples_per_s']
            if '1t' in runs:
                result['lazy_over_preloaded'] = round(r['samples_per_s'] / result['samples_per_s_1t'], 3)
        if '2x1t' in runs:
            seeds = run_seeds(data, os.path.join(tmp, 'seeds'), args.steps, args.batch)
            result['cpu_2x1t'] = seeds
            result['samples_per_s_2x1t'] = seeds['samples_per_s']
        result['cpu_native_bf16'] = native_bf16()
        if result['cpu_native_bf16'] and '1t' in runs:
            cpu_bf16 = run(data, os.path.join(tmp, 'cpu_bf16'), 'cpu', args.steps, args.batch, 1, True)
            result['cpu_bf16'] = cpu_bf16
            result['bf16_samples_per_s'] = cpu_bf16['samples_per_s']
            result['bf16_over_fp32'] = round(cpu_bf16['samples_per_s'] / result['samples_per_s_1t'], 3)
        else:
            result['bf16'] = ('not run: emulated on this CPU (no %s flag), where train refuses '
                              'bf16_autocast' % ' or '.join(NATIVE_BF16_FLAGS))
        if torch.cuda.is_available():
            gpu = run(data, os.path.join(tmp, 'gpu'), 'cuda', args.steps, args.batch, 1)
            gpu['device_name'] = torch.cuda.get_device_name(0)
            result['gpu'] = gpu
            result['gpu_samples_per_s'] = gpu['samples_per_s']
        result['load_average_1min'] = round(os.getloadavg()[0], 2)
        print(json.dumps(result))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    main()
