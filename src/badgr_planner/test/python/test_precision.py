"""The reduced-precision planner path: the same decisions as fp32 on recorded inputs, and the fallback of
`precision: auto` on a CPU without native bf16 (the choice itself is gtested with simulated CPUs); the
shipped model file itself."""
import json
import os
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest

from badgr_planner import inputs
from badgr_planner.tools import find_tool

PKG = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODEL = os.path.join(PKG, 'models', 'default', 'model.pt')
# 12 planning steps (3 s) of the shipped model approaching thick grass off-road (offroad_dense 101, pair 0;
# `rosrun badgr_planner planner_inputs EPISODE.bag OUT --start-s 13 --max-steps 12`): collision
# probabilities of 0.3-0.9 among the samples, the hardest decisions of the episode.
RECORDED = os.path.join(PKG, 'test', 'data', 'offroad_thick_grass_inputs.npz')


def _json(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope='module')
def recorded():
    with tempfile.TemporaryDirectory() as d:
        steps = inputs.write_raw(inputs.load(RECORDED), d)
        yield d, steps


def _agreement(recorded, precision):
    d, steps = recorded
    return _json([find_tool('badgr_planner_agreement'), '--model', MODEL, '--inputs', d,
                  '--steps', str(steps), '--precision', precision, '--threads', '1'])


def _cpu_flags():
    with open('/proc/cpuinfo') as f:
        for line in f:
            if line.startswith('flags'):
                return set(line.split(':', 1)[1].split())
    return set()


def test_the_recorded_inputs_are_what_the_planner_saw():
    rec = inputs.load(RECORDED)
    assert rec['images'].shape == (12,) + inputs.model_image_hw(MODEL) + (3,)  # the model.json's 96 x 128
    assert rec['means'].shape == (12, 12, 2)
    assert np.allclose(rec['means'][..., 0], 0.8)  # the fixed linear velocity of the released code
    assert ((rec['elapsed'] > 0.15) & (rec['elapsed'] < 0.35)).all()  # 4 Hz on a 10 Hz camera
    assert rec['images'].std() > 10  # a real frame, not a blank one


def test_fp32_against_itself_is_exact(recorded):
    r = _agreement(recorded, 'fp32')
    assert r['precision'] == 'fp32'
    assert r['agreement'] == 1.0 and r['angular_diff_max'] == 0.0 and r['collision_diff_max'] == 0.0


def _bf16_capable():
    """oneDNN runs bf16 (natively or emulated) from AVX512 (avx512_core) on, or with AVX-NE-CONVERT."""
    f = _cpu_flags()
    return {'avx512f', 'avx512bw', 'avx512vl', 'avx512dq'} <= f or 'avx_ne_convert' in f


def test_bf16_keeps_the_decisions(recorded):
    d, steps = recorded
    out = subprocess.run([find_tool('badgr_planner_agreement'), '--model', MODEL, '--inputs', d,
                          '--steps', str(steps), '--precision', 'bf16', '--threads', '1'],
                         capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        # only a CPU oneDNN cannot run bf16 on may refuse, and then at load with the planner's own words
        assert not _bf16_capable(), out.stderr
        assert 'precision bf16: this CPU' in out.stderr and 'use precision auto or fp32' in out.stderr, \
            out.stderr
        return
    r = json.loads(out.stdout.strip().splitlines()[-1])
    assert r['precision'] == 'bf16'
    # bf16 really ran: its probabilities differ from fp32's
    assert r['collision_diff_max'] > 1e-4, r
    # predicted collision probabilities within 0.02 of fp32's (the issue's figure), of all N x H samples
    assert r['collision_within_tolerance'] >= 0.999, r
    assert r['collision_diff_max'] < 0.05, r
    # the executed angular command within 0.02 rad/s of fp32's: 11 of these 12 hardest steps (the 148 steps
    # of the whole episode: 146, bench/planner.py), and never far off
    assert r['agreement'] >= 11 / 12, r
    assert r['angular_diff_max'] < 0.05, r


def test_auto_follows_the_cpu_and_says_why():
    r = _json([find_tool('badgr_planner_bench'), '--model', MODEL, '--iters', '1', '--warmup', '0',
               '--samples', '64', '--threads', '1', '--precision', 'auto'])
    native = bool({'avx512_bf16', 'amx_bf16'} & _cpu_flags())
    assert r['precision'] == ('bf16' if native else 'fp32'), r
    assert r['native'] is True
    if not native:
        assert 'falling back' in r['precision_reason'], r


def test_the_shipped_model_carries_no_trace_source_ranges():
    # the exporter strips them (badgr_learning.model.strip_debug_info): they name the exporting machine's
    # file paths, which would ship in model.pt and show in every TorchScript error
    names = zipfile.ZipFile(MODEL).namelist()
    assert not [n for n in names if n.endswith('.debug_pkl')], names
