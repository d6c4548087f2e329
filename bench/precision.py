#!/usr/bin/env python3
"""The planner's model forward at reduced precision on this CPU, against fp32, in one process (#12).

    python bench/precision.py [--n 4096] [--threads 1] [--rounds 3]

The shipped model's weights (models/default/model_state.pt) in the eager BadgrModel at the model's H, one
image and N random action sequences: fp32, int8 dynamic quantisation of the Linear and LSTM layers
(torch.ao.quantization.quantize_dynamic, the engine torch picks), and bf16 autocast where the CPU has
AVX512-BF16 or AMX (else skipped and said). Rounds interleave the variants; each figure is the median of
the per-round medians. Outputs are compared with fp32 (max |collision probability difference|). Last line:
one JSON object.
"""

import argparse
import json
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'badgr_learning', 'src'))

import torch  # noqa: E402

from badgr_learning.cpu import cpu_flags  # noqa: E402


def timed(fn, img, acts, reps):
    with torch.no_grad():
        for _ in range(2):
            fn(img, acts)
        ts = []
        for _ in range(reps):
            t = time.perf_counter()
            fn(img, acts)
            ts.append((time.perf_counter() - t) * 1e3)
    return statistics.median(ts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--n', type=int, default=4096)
    ap.add_argument('--threads', type=int, default=1)
    ap.add_argument('--rounds', type=int, default=3)
    ap.add_argument('--reps', type=int, default=7)
    a = ap.parse_args()
    from badgr_learning.model import BadgrModel
    from badgr_learning.train import load_init_weights
    torch.set_num_threads(a.threads)
    mdir = os.path.join(ROOT, 'src', 'badgr_planner', 'models', 'default')
    with open(os.path.join(mdir, 'model.json')) as f:
        meta = json.load(f)
    h = int(meta['horizon'])
    model = BadgrModel.from_config(meta)
    load_init_weights(model, mdir)
    model.eval()
    g = torch.Generator().manual_seed(0)
    shape = (1, meta['image_height'], meta['image_width'], 3)
    img = torch.randint(0, 256, shape, dtype=torch.uint8, generator=g)
    lo, hi = torch.tensor(meta['action_low']), torch.tensor(meta['action_high'])
    acts = lo + (hi - lo) * torch.rand(a.n, h, 2, generator=g)
    variants = {'fp32': model}
    variants['int8_dynamic'] = torch.ao.quantization.quantize_dynamic(
        model, {torch.nn.Linear, torch.nn.LSTM}, dtype=torch.qint8)
    flags = cpu_flags()
    bf16 = bool(flags & {'avx512_bf16', 'amx_bf16'})
    if bf16:
        def bf16_fwd(i, x):
            with torch.autocast('cpu', dtype=torch.bfloat16):
                return model(i, x)
        variants['bf16_autocast'] = bf16_fwd
    with torch.no_grad():
        ref = torch.sigmoid(model(img, acts)[0])
        diff = {k: float((torch.sigmoid(f(img, acts)[0].float()) - ref).abs().max())
                for k, f in variants.items()}
    per = {k: [] for k in variants}
    for _ in range(a.rounds):
        for k, f in variants.items():
            per[k].append(timed(f, img, acts, a.reps))
    ms = {k: round(statistics.median(v), 2) for k, v in per.items()}
    for k in variants:
        print('%-14s %8.2f ms  (x%.2f of fp32)  max |d collision prob| %.3f'
              % (k, ms[k], ms[k] / ms['fp32'], diff[k]))
    if not bf16:
        print('bf16: skipped, the CPU has neither avx512_bf16 nor amx_bf16')
    print(json.dumps({'n': a.n, 'horizon': h, 'threads': a.threads, 'engine': torch.backends.quantized.engine,
                      'torch': torch.__version__, 'ms_p50': ms, 'collision_prob_max_diff': diff,
                      'bf16_supported': bf16}))


if __name__ == '__main__':
    main()
