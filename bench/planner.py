#!/usr/bin/env python3
"""Planning-step latency of the MPPI planner at N 4096, H 8: C++ core (badgr_planner_bench, LibTorch) and
the Python reference (torch eager) in the same run, against the lower bound from the model's FLOPs at the
machine's measured single-precision matmul rate.

    python bench/planner.py [--iters 200] [--threads 2]

A full step is sampling + model + reward + update. The model is the paper's architecture
(badgr_learning.model.BadgrModel) with seeded random weights: latency does not depend on the weights.
Prints one JSON object as its last line.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'badgr_planner', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'badgr_learning', 'src'))

from badgr_learning.model import BadgrModel, ShippedModel, export_torchscript  # noqa: E402
from badgr_planner.reference import ReferencePlanner  # noqa: E402


def find_tool(name):
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        path = os.path.join(prefix, 'lib', 'badgr_planner', name)
        if prefix and os.access(path, os.X_OK):
            return path
    raise SystemExit('%s not found under CMAKE_PREFIX_PATH: build the workspace and source its setup' % name)


def sgemm_gflops(n=1024, reps=20):
    a, b = torch.randn(n, n), torch.randn(n, n)
    for _ in range(3):
        torch.mm(a, b)
    best = float('inf')
    for _ in range(reps):
        t = time.perf_counter()
        torch.mm(a, b)
        best = min(best, time.perf_counter() - t)
    return 2.0 * n ** 3 / best / 1e9


def model_flops(model, n):
    """Multiply-adds x 2 of one planning forward: CNN once, then per-sequence action MLP, LSTM, head."""
    h, w = model.image_height, model.image_width
    flops = 0
    c_in = 3
    for conv in (model.conv1, model.conv2, model.conv3):
        k, s = conv.kernel_size[0], conv.stride[0]
        h, w = (h - k) // s + 1, (w - k) // s + 1
        flops += 2 * conv.out_channels * h * w * c_in * k * k
        c_in = conv.out_channels
    for fc in (model.fc1, model.fc2, model.fc3, model.fc4):
        flops += 2 * fc.in_features * fc.out_features
    per_step = sum(2 * fc.in_features * fc.out_features
                   for fc in (model.act1, model.act2, model.head1, model.head2))
    units, inp = model.lstm.hidden_size, model.lstm.input_size
    per_step += 2 * 4 * units * (inp + units)
    return flops + n * model.horizon * per_step


def percentiles(ms):
    ms = np.asarray(ms)
    return float(np.percentile(ms, 50)), float(np.percentile(ms, 99))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--iters', type=int, default=200)
    ap.add_argument('--threads', type=int, default=2)
    ap.add_argument('--samples', type=int, default=4096)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    N = args.samples
    torch.manual_seed(0)
    model = BadgrModel().eval()
    with tempfile.TemporaryDirectory() as d:
        export_torchscript(model, d, config={'source': 'bench/planner.py'})
        tool = [find_tool('badgr_planner_bench'), '--model', os.path.join(d, 'model.pt'),
                '--iters', str(args.iters), '--samples', str(N), '--threads', str(args.threads)]
        out = subprocess.run(tool, capture_output=True, text=True, timeout=1800)
        if out.returncode != 0:
            raise SystemExit('badgr_planner_bench failed: ' + out.stderr)
        cpp = json.loads(out.stdout.strip().splitlines()[-1])

    # Python reference: the same step (sampling, model, reward, update) in torch eager.
    planner = ReferencePlanner(ShippedModel(model).eval(), num_samples=N, seed=1)
    img = torch.randint(0, 256, (1, 96, 128, 3), dtype=torch.uint8)
    py_ms = []
    for i in range(20 + max(20, args.iters // 2)):
        t = time.perf_counter()
        planner.step(img, (20.0, 5.0))
        if i >= 20:
            py_ms.append(1000 * (time.perf_counter() - t))
    py50, py99 = percentiles(py_ms)

    gflops = sgemm_gflops()
    flops = model_flops(model, N)
    bound_ms = flops / (gflops * 1e9) * 1000
    load = os.getloadavg()[0]
    result = {
        'cpp_ms_p50': round(cpp['cpp_ms_p50'], 2), 'cpp_ms_p99': round(cpp['cpp_ms_p99'], 2),
        'cpp_model_ms_p50': round(cpp['cpp_model_ms_p50'], 2),
        'cpp_non_model_ms_p50': round(cpp['cpp_non_model_ms_p50'], 2),
        'python_ms_p50': round(py50, 2), 'python_ms_p99': round(py99, 2),
        'flop_bound_ms': round(bound_ms, 2), 'model_gflop': round(flops / 1e9, 3),
        'sgemm_gflops': round(gflops, 1),
        'speedup_vs_python': round(py50 / cpp['cpp_ms_p50'], 2),
        'cpp_over_bound': round(cpp['cpp_ms_p50'] / bound_ms, 2),
        'samples': N, 'horizon': 8, 'threads': args.threads, 'iters': args.iters,
        'load_avg_1min': round(load, 2), 'torch': torch.__version__,
    }
    print(json.dumps(result))


if __name__ == '__main__':
    main()
