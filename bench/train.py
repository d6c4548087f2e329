#!/usr/bin/env python3
"""Training throughput of badgr_learning.train (windows per second), on CPU and on a GPU if present.

    python bench/train.py [--steps 120] [--batch 32] [--threads 1]

Writes a synthetic dataset (2 files x 1000 steps of random images of the training config's size, commands
uniform in its action limits, an episode every 50 steps ending in a collision) and runs the real training
loop (DataLoader over H = 8 windows, 50/50 sampler, model, losses, L2, Adam) for --steps steps per device.
samples_per_s is the median of the logged rates after the first 20 steps (warm-up), with --threads torch
threads (1, the training default); on a machine with several cores the run is repeated with one thread per
core (cpu_all_threads). The CPU run is repeated with `bf16_autocast` (cpu_bf16, bf16_samples_per_s, and
bf16_over_fp32 measured in the same process; faster only on a CPU with AVX512-BF16 / AMX, whose presence
is reported as cpu_native_bf16). Last line: one JSON object.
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
from badgr_learning import train as T  # noqa: E402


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


def cpu_native_bf16():
    try:
        with open('/proc/cpuinfo') as f:
            flags = next((ln.split(':', 1)[1].split() for ln in f if ln.startswith('flags')), [])
    except OSError:
        return None
    return bool({'avx512_bf16', 'amx_bf16'} & set(flags))


def run(data, out, device, steps, batch, threads, bf16=False):
    cfg = T.load_config(overrides={'steps': steps, 'batch_size': batch, 'device': device, 'log_every': 10,
                                   'eval_every': 10 ** 9, 'checkpoint_every': 10 ** 9, 'progress': False,
                                   'threads': threads, 'holdout_fraction': 0.5, 'bf16_autocast': bf16})
    t = time.time()
    T.train(data, out, cfg)
    wall = time.time() - t
    rows = [r for r in csv.DictReader(open(os.path.join(out, 'log.csv'))) if r['split'] == 'train']
    rates = [float(r['samples_per_s']) for r in rows if int(r['step']) > 20]
    return {'samples_per_s': round(statistics.median(rates), 1), 'steps': steps, 'batch_size': batch,
            'run_wall_s': round(wall, 1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--steps', type=int, default=120)
    ap.add_argument('--batch', type=int, default=32)
    ap.add_argument('--threads', type=int, default=1, help='torch threads on CPU (the config default, 1)')
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix='badgr-bench-train-')
    try:
        data = os.path.join(tmp, 'data')
        make_dataset(data)
        result = {'bench': 'train', 'torch': torch.__version__, 'cpus': os.cpu_count(),
                  'torch_threads': args.threads or torch.get_num_threads(), 'load_average_1min_start':
                  round(os.getloadavg()[0], 2)}
        cpu = run(data, os.path.join(tmp, 'cpu'), 'cpu', args.steps, args.batch, args.threads)
        result['cpu'] = cpu
        result['samples_per_s'] = cpu['samples_per_s']
        cpu_bf16 = run(data, os.path.join(tmp, 'cpu_bf16'), 'cpu', args.steps, args.batch, args.threads, True)
        result['cpu_bf16'] = cpu_bf16
        result['bf16_samples_per_s'] = cpu_bf16['samples_per_s']
        result['bf16_over_fp32'] = round(cpu_bf16['samples_per_s'] / cpu['samples_per_s'], 3)
        result['cpu_native_bf16'] = cpu_native_bf16()
        if (os.cpu_count() or 1) > 1 and args.threads == 1:
            # the same with torch's default threads (all cores), for comparison
            allc = run(data, os.path.join(tmp, 'cpu_all'), 'cpu', args.steps, args.batch, os.cpu_count())
            allc['threads'] = os.cpu_count()
            result['cpu_all_threads'] = allc
        if torch.cuda.is_available():
            gpu = run(data, os.path.join(tmp, 'gpu'), 'cuda', args.steps, args.batch, args.threads)
            gpu['device_name'] = torch.cuda.get_device_name(0)
            result['gpu'] = gpu
            result['gpu_samples_per_s'] = gpu['samples_per_s']
        result['load_average_1min'] = round(os.getloadavg()[0], 2)
        print(json.dumps(result))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    main()
