#!/usr/bin/env python3
"""Planning-step latency of the MPPI planner at N 4096 and the shipped model's H (model.json, 12): C++ core
(badgr_planner_bench, LibTorch) at the precision `auto` picks (bf16 on a CPU with AVX512-BF16 / AMX-BF16, else
fp32) and at fp32, and the Python reference (torch eager), in the same run, against the lower bound from the
model's FLOPs at the machine's measured matmul rate at that precision; the decisions of bf16 against fp32 on
recorded planner inputs; and how the step scales with N and H.

    python bench/planner.py [--iters 200] [--threads 2] [--precision auto|fp32|bf16] [--inputs NPZ]
                            [--horizon H] [--repeats 3] [--model MODEL_PT]

The fp32 bound's rate is timed inside the C++ run, beside the steps (a 1024^3 product after every 10th step,
the best of them), so a CPU shared with other work slows bound and step alike; the fp32 run is repeated
`--repeats` times and `cpp_over_bound` is the median of the runs' step p50 / bound (`cpp_over_bound_min`,
`cpp_over_bound_runs`: the others). The model is exported as the planner ships it (badgr_learning's
export_torchscript: planning_module.PlanningModule, traced and frozen: the CNN, then badgr_planner's fused
operator badgr::action_lstm; `action_lstm_kernel`: the kernel it ran, avx2_fma or scalar).

A full step is sampling + model + reward + update. The latency model is the paper's architecture
(badgr_learning.model.BadgrModel) with seeded random weights: latency does not depend on the weights.
`--model MODEL_PT` times a given model.pt instead (a trained one, or an ensemble of `rosrun badgr_learning
ensemble`) at its model.json's H (`--horizon` is then refused), its bound the architecture's FLOPs times
model.json's `ensemble` (1 without it), the Python reference with that model.pt (optimised for inference, as
the planner loads it), and `scaling` at N 1024, 4096, 16384 only (a 2H model is not exported from it). The
agreement uses the shipped model on the recorded inputs (default: the 12 thick-grass steps of
badgr_planner's test data; a whole episode with `rosrun badgr_planner planner_inputs EPISODE.bag OUT.npz`).
`agreement` is the fraction of steps whose executed angular command is within 0.02 rad/s of fp32's, for the
precision used (1 when that is fp32); `agreement_bf16` always measures bf16 (emulated, so slow, on a CPU
without it; null with `bf16_error` on a CPU oneDNN cannot run bf16 on, below AVX512). `scaling`: C++ p50
at N 1024, 4096, 16384 (at H) and at 2H (N 4096), and the exponent of time against N x H fitted to them.
Prints one JSON object as its last line.
"""
import argparse
import dataclasses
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

from badgr_learning.model import BadgrModel, ShippedModel, export_torchscript, model_horizon  # noqa: E402
from badgr_learning.model import load_for_inference, load_metadata_checked  # noqa: E402
from badgr_learning.train import load_config  # noqa: E402
from badgr_planner.reference import ReferencePlanner  # noqa: E402
from badgr_planner.tools import find_tool  # noqa: E402


def matmul_gflops(dtype=torch.float32, n=1024, reps=20):
    a, b = torch.randn(n, n).to(dtype), torch.randn(n, n).to(dtype)
    for _ in range(3):
        torch.mm(a, b)
    best = float('inf')
    for _ in range(reps):
        t = time.perf_counter()
        torch.mm(a, b)
        best = min(best, time.perf_counter() - t)
    return 2.0 * n ** 3 / best / 1e9


def run_json(cmd, allow_fail=False):
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if out.returncode != 0:
        if allow_fail:
            return {'error': out.stderr.strip().splitlines()[-1] if out.stderr.strip() else 'failed'}
        raise SystemExit('%s failed: %s' % (os.path.basename(cmd[0]), out.stderr))
    return json.loads(out.stdout.strip().splitlines()[-1])


def agreement(precision, inputs_npz, threads):
    """bf16 against fp32 on recorded inputs; {'error': ...} on a CPU that cannot run bf16 (no AVX512)."""
    from badgr_planner import inputs
    shipped = os.path.join(ROOT, 'src', 'badgr_planner', 'models', 'default', 'model.pt')
    with tempfile.TemporaryDirectory() as d:
        steps = inputs.write_raw(inputs.load(inputs_npz), d)
        return run_json([find_tool('badgr_planner_agreement'), '--model', shipped, '--inputs', d,
                         '--steps', str(steps), '--precision', precision, '--threads', str(threads)],
                        allow_fail=True)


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
    shipped = os.path.join(ROOT, 'src', 'badgr_planner', 'models', 'default', 'model.pt')
    ap.add_argument('--horizon', type=int, default=None,
                    help="H of the latency model (default: the shipped model's, model.json)")
    ap.add_argument('--model', metavar='MODEL_PT',
                    help='time this model.pt (model.json beside it; an ensemble too) instead of the '
                         'random-weight latency model')
    ap.add_argument('--repeats', type=int, default=3, help='fp32 C++ runs, each with its own bound')
    ap.add_argument('--precision', default='auto', choices=['auto', 'fp32', 'bf16'])
    recorded = os.path.join(ROOT, 'src', 'badgr_planner', 'test', 'data', 'offroad_thick_grass_inputs.npz')
    ap.add_argument('--inputs', default=recorded,
                    help='recorded planner inputs (.npz of planner_inputs) for the agreement')
    ap.add_argument('--scaling-iters', type=int, default=20)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    if args.model and args.horizon is not None:
        ap.error('--horizon: a given --model runs at its own H (model.json)')
    N, H = args.samples, model_horizon(args.model or shipped) if args.horizon is None else args.horizon
    torch.manual_seed(0)
    if args.model:
        meta = load_metadata_checked(
            os.path.join(os.path.dirname(os.path.abspath(args.model)), 'model.json'), {})
        # the architecture of one member at the model's size and H (weights do not change the FLOPs)
        model = BadgrModel.from_config(meta).eval()
        members = int(meta.get('ensemble') or 1)
    else:
        # the training defaults' size and limits at H (the weights do not depend on H: the LSTM steps over
        # the actions, so one set of weights serves H and 2H)
        base = BadgrModel.from_config(load_config()).eval()
        model = BadgrModel(dataclasses.replace(base.config, horizon=H)).eval()
        model.load_state_dict(base.state_dict())
        members = 1
    flops = members * model_flops(model, N)
    with tempfile.TemporaryDirectory() as d:
        if args.model:
            model_pt = os.path.abspath(args.model)
            contract = meta
        else:
            export_torchscript(model, d, config={'source': 'bench/planner.py'})
            model_pt = os.path.join(d, 'model.pt')
            with open(os.path.join(d, 'model.json')) as f:
                contract = json.load(f)  # the model's image size and H, as the planner reads them
        tool = [find_tool('badgr_planner_bench'), '--model', model_pt, '--threads', str(args.threads)]
        cpp = run_json(tool + ['--iters', str(args.iters), '--samples', str(N),
                               '--precision', args.precision])
        runs = [cpp] if cpp['precision'] == 'fp32' else []
        while len(runs) < max(1, args.repeats):
            runs.append(run_json(tool + ['--iters', str(args.iters), '--samples', str(N),
                                         '--precision', 'fp32']))
        ratios = [r['cpp_ms_p50'] / (flops / (r['sgemm_gflops_max'] * 1e9) * 1000) for r in runs]
        fp32 = runs[int(np.argsort(ratios)[len(ratios) // 2])]  # the median run
        sweep = ((1024, H), (4096, H), (16384, H))
        d2 = os.path.join(d, 'h2')
        if not args.model:
            long = BadgrModel(dataclasses.replace(model.config, horizon=2 * H)).eval()
            long.load_state_dict(model.state_dict())
            export_torchscript(long, d2, config={'source': 'bench/planner.py'})
            sweep += ((4096, 2 * H),)
        scaling = {}
        for n, h in sweep:
            path = os.path.join(d2, 'model.pt') if h == 2 * H else model_pt
            r = run_json([tool[0], '--model', path] + tool[3:] + [
                '--iters', str(args.scaling_iters), '--warmup', '3', '--samples', str(n),
                '--precision', cpp['precision']])
            scaling['N%d_H%d' % (n, h)] = round(r['cpp_ms_p50'], 2)
        nh = np.log([n * h for n, h in sweep])
        scaling['exponent_vs_NH'] = round(float(np.polyfit(nh, np.log(list(scaling.values())), 1)[0]), 3)
    bf16 = agreement('bf16', args.inputs, args.threads)
    used = bf16['agreement'] if cpp['precision'] == 'bf16' else 1.0

    # Python reference: the same step (sampling, model, reward, update) in torch eager.
    py_model = load_for_inference(model_pt) if args.model else ShippedModel(model).eval()
    planner = ReferencePlanner(py_model, num_samples=N, seed=1,
                               horizon=contract['horizon'], dt=contract['dt'],
                               action_low=contract['action_low'], action_high=contract['action_high'])
    img = torch.randint(0, 256, (1, contract['image_height'], contract['image_width'], 3), dtype=torch.uint8)
    py_ms = []
    for i in range(20 + max(20, args.iters // 2)):
        t = time.perf_counter()
        planner.step(img, (20.0, 5.0))
        if i >= 20:
            py_ms.append(1000 * (time.perf_counter() - t))
    py50, py99 = percentiles(py_ms)

    gflops = matmul_gflops()  # this process's own rate, after the C++ runs (for the record)
    fp32_rate = float(fp32['sgemm_gflops_max'])
    rate = matmul_gflops(torch.bfloat16) if cpp['precision'] == 'bf16' else fp32_rate
    bound_ms = flops / (rate * 1e9) * 1000
    fp32_bound_ms = flops / (fp32_rate * 1e9) * 1000
    load = os.getloadavg()[0]
    result = {
        'cpp_ms_p50': round(cpp['cpp_ms_p50'], 2), 'cpp_ms_p99': round(cpp['cpp_ms_p99'], 2),
        'cpp_model_ms_p50': round(cpp['cpp_model_ms_p50'], 2),
        'cpp_non_model_ms_p50': round(cpp['cpp_non_model_ms_p50'], 2),
        'cpp_fp32_ms_p50': round(fp32['cpp_ms_p50'], 2), 'cpp_fp32_ms_p99': round(fp32['cpp_ms_p99'], 2),
        'precision': cpp['precision'], 'precision_reason': cpp['precision_reason'],
        'agreement': round(used, 4), 'agreement_bf16': bf16.get('agreement'),
        'agreement_steps': bf16.get('steps'), 'bf16_angular_diff_max': bf16.get('angular_diff_max'),
        'bf16_collision_diff_max': bf16.get('collision_diff_max'),
        'bf16_collision_within_0p02': bf16.get('collision_within_tolerance'),
        'bf16_native': bf16.get('native'), 'bf16_error': bf16.get('error'), 'scaling': scaling,
        'python_ms_p50': round(py50, 2), 'python_ms_p99': round(py99, 2),
        'flop_bound_ms': round(bound_ms, 2), 'fp32_flop_bound_ms': round(fp32_bound_ms, 2),
        'model_gflop': round(flops / 1e9, 3),
        'sgemm_gflops': round(gflops, 1), 'sgemm_gflops_in_run': round(fp32_rate, 1),
        'matmul_gflops_at_precision': round(rate, 1),
        'speedup_vs_python': round(py50 / cpp['cpp_ms_p50'], 2),
        # at the precision used: the fp32 runs' median, or the bf16 run against the bf16 matmul rate
        'cpp_over_bound': round(float(np.median(ratios)) if cpp['precision'] == 'fp32'
                                else cpp['cpp_ms_p50'] / bound_ms, 2),
        'cpp_fp32_over_bound': round(float(np.median(ratios)), 2),
        'cpp_fp32_over_bound_min': round(min(ratios), 2),
        'cpp_fp32_over_bound_runs': [round(x, 2) for x in ratios],
        'action_lstm_kernel': fp32.get('action_lstm_kernel'),
        'samples': N, 'horizon': contract['horizon'], 'threads': args.threads, 'iters': args.iters,
        'repeats': len(runs), 'load_avg_1min': round(load, 2), 'torch': torch.__version__,
        'model': os.path.basename(os.path.dirname(model_pt)) if args.model else None, 'members': members,
    }
    print(json.dumps(result))


if __name__ == '__main__':
    main()
