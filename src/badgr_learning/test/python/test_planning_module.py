"""PlanningModule (what model.pt runs) gives ShippedModel's outputs: eager, traced, frozen and optimised; its
operator badgr::action_lstm (badgr_planner's libbadgr_planner_ops) against ATen: the module's own ATen
form (forward_aten) and a plain LSTMCell loop at sizes that exercise every tail of its blocking."""

import math
import os
import subprocess
import sys
import warnings

import pytest
import torch

from badgr_learning.model import BadgrModel, ModelConfig, ShippedModel, export_torchscript, load_for_inference
from badgr_learning import planning_module
from badgr_learning.planning_module import PlanningModule, _gate_rows


@pytest.fixture(autouse=True, scope='module')
def _ops():
    planning_module.load_ops()  # torch.ops.badgr.* below (PlanningModule loads them itself)


def _model(horizon, seed=0):
    torch.manual_seed(seed)
    m = BadgrModel(ModelConfig(96, 128, horizon, (0.75, -1.0), (1.25, 1.0))).eval()
    with torch.no_grad():  # biases and weights larger than the default init: saturated and open gates too
        for p in m.lstm.parameters():
            p.mul_(4.0)
    return m


def _inputs(n, horizon, seed=1):
    g = torch.Generator().manual_seed(seed)
    img = torch.randint(0, 256, (1, 96, 128, 3), dtype=torch.uint8, generator=g)
    r = torch.rand(n, horizon, 2, generator=g)
    return img, torch.stack([0.75 + 0.5 * r[..., 0], -1 + 2 * r[..., 1]], -1)


def _max_diff(a, b):
    assert [x.shape for x in a] == [y.shape for y in b]
    return max(float((x - y).abs().max()) for x, y in zip(a, b))


def test_gate_identities_hand_arithmetic():
    # PyTorch stacks the gates i, f, g, o; the module uses i, f, o, g: U 2 -> rows 0 1 2 3 6 7 4 5
    assert _gate_rows(2).tolist() == [0, 1, 2, 3, 6, 7, 4, 5]
    # tanh(x) = 2 sigmoid(2x) - 1: x 0.5 -> tanh 0.462117; sigmoid(1) 0.731059 -> 2 * 0.731059 - 1 = 0.462117
    x = torch.tensor([0.5, -3.0, 0.0, 9.0])
    torch.testing.assert_close(2 * torch.sigmoid(2 * x) - 1, torch.tanh(x), atol=2e-7, rtol=0)
    assert math.isclose(2 * (1 / (1 + math.exp(-1.0))) - 1, 0.462117, abs_tol=1e-6)
    # one row [h~ 64 | x 16 | 1 | padding]: 64 + 16 + 1 = 81 floats, rounded up to 88 (11 x 8)
    assert PlanningModule(_model(8)).width == 88


@pytest.mark.parametrize('horizon', [1, 8, 12])
@pytest.mark.parametrize('n', [1, 5, 13, 300])
def test_eager_matches_shipped_model(horizon, n):
    # N 13: two register blocks of 6 rows and a tail of 1 (the operator takes 12 rows at a time)
    m = _model(horizon)
    img, acts = _inputs(n, horizon)
    pm = PlanningModule(m)
    with torch.no_grad():
        ref = ShippedModel(m)(img, acts)
        assert _max_diff(pm(img, acts), ref) <= 1e-5
        assert _max_diff(pm.forward_aten(img, acts), ref) <= 1e-5
        assert _max_diff(pm(img, acts), pm.forward_aten(img, acts)) <= 1e-5


def _linear(x, w, b):
    return x @ w.t() + b


def _action_lstm_aten(x, in1_w, in1_b, in2_w, in2_b, h0, c0, w_ih, w_hh, b_ih, b_hh, out1_w, out1_b, out2_w,
                      out2_b):
    """badgr::action_lstm's definition (badgr_planner/ops.hpp) in plain ATen, step by step."""
    n, steps = x.shape[:2]
    h, c = h0.expand(n, -1), c0.expand(n, -1)
    ys = []
    for t in range(steps):
        z = _linear(torch.relu(_linear(x[:, t], in1_w, in1_b)), in2_w, in2_b)
        i, f, g, o = (_linear(z, w_ih, b_ih) + _linear(h, w_hh, b_hh)).chunk(4, 1)
        c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(g)
        h = torch.sigmoid(o) * torch.tanh(c)
        ys.append(_linear(torch.relu(_linear(h, out1_w, out1_b)), out2_w, out2_b))
    return torch.stack(ys, 1)


def _op_args(n, steps, din, d1, inputs, units, m1, out, seed=0, scale=1.0):
    g = torch.Generator().manual_seed(seed)

    def r(*shape):
        return scale * (2 * torch.rand(*shape, generator=g) - 1)
    return (r(n, steps, din), r(d1, din), r(d1), r(inputs, d1), r(inputs), r(1, units), r(1, units),
            r(4 * units, inputs), r(4 * units, units), r(4 * units), r(4 * units), r(m1, units), r(m1),
            r(out, m1), r(out))


@pytest.mark.parametrize('sizes', [
    # N, H, Din, D1, I, U, M, O: the model's; then sizes off every multiple the kernels use (16 columns per
    # weight tile, 8 units per vector, 6 rows per block, 12 per group)
    (300, 12, 2, 16, 16, 64, 32, 4),
    (13, 5, 3, 20, 5, 13, 17, 3),
    (7, 1, 1, 1, 1, 1, 1, 1),
    (25, 3, 4, 33, 18, 40, 48, 20),
])
def test_operator_matches_a_plain_lstm(sizes):
    # weights up to 1.5: saturated and open gates both occur, outputs up to ~40; against the definition in
    # float64: float32's rounding, as ATen's (which lands 2e-6 to 5e-5 from it here)
    args = _op_args(*sizes, scale=1.5)
    with torch.no_grad():
        got, ref = torch.ops.badgr.action_lstm(*args), _action_lstm_aten(*[a.double() for a in args])
    assert got.dtype == torch.float32 and got.shape == ref.shape == (sizes[0], sizes[1], sizes[7])
    assert float((got.double() - ref).abs().max()) <= 5e-6 * max(1.0, float(ref.abs().max()))


def test_operator_keeps_nan_and_refuses_bad_shapes():
    args = list(_op_args(12, 4, 2, 16, 16, 64, 32, 4))
    args[0] = args[0].clone()
    args[0][3, 2, 0] = float('nan')  # sequence 3 from step 2 on
    with torch.no_grad():
        y = torch.ops.badgr.action_lstm(*args)
    assert torch.isnan(y[3, 2:]).all() and torch.isfinite(y[3, :2]).all()
    assert torch.isfinite(y[torch.arange(12) != 3]).all()
    bad = list(args)
    bad[5] = bad[5].expand(2, -1)  # h0 for two images
    with pytest.raises(RuntimeError, match=r'one initial state for all N sequences.*image batch of 2'):
        torch.ops.badgr.action_lstm(*bad)
    bad = list(args)
    bad[7] = bad[7][:, :15]  # w_ih with one input too few
    with pytest.raises(RuntimeError, match=r'w_ih has shape \[256, 15\], expected \[256, 16\]'):
        torch.ops.badgr.action_lstm(*bad)
    with pytest.raises(RuntimeError, match='x must be a floating-point tensor, got Long'):
        torch.ops.badgr.action_lstm(args[0].long(), *args[1:])
    # other floating types are computed in fp32 (bf16 autocast hands it bf16 states): the same as converting
    with torch.no_grad():
        half = [a.bfloat16() if i in (5, 6) else a for i, a in enumerate(args)]
        conv = [a.bfloat16().float() if i in (5, 6) else a for i, a in enumerate(args)]
        got = torch.ops.badgr.action_lstm(*half)
        assert got.dtype == torch.float32
        assert torch.equal(torch.nan_to_num(got), torch.nan_to_num(torch.ops.badgr.action_lstm(*conv)))


def test_scalar_kernel_matches(tmp_path):
    # the fallback for CPUs without AVX2/FMA, forced in a fresh process (the choice is made once)
    code = ('import torch\n'
            'from badgr_learning.planning_module import load_ops\n'
            'load_ops()\n'
            'a = torch.load(%r)\n'
            'print(torch.ops.badgr.action_lstm_kernel())\n'
            'torch.save(torch.ops.badgr.action_lstm(*a), %r)\n')
    args = _op_args(13, 5, 3, 20, 5, 13, 17, 3, scale=1.5)
    torch.save(args, str(tmp_path / 'args.pt'))
    env = dict(os.environ, BADGR_ACTION_LSTM_KERNEL='scalar')
    out = subprocess.run([sys.executable, '-c', code % (str(tmp_path / 'args.pt'), str(tmp_path / 'y.pt'))],
                         env=env, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ['scalar']
    with torch.no_grad():
        ref = _action_lstm_aten(*[a.double() for a in args])
        got = torch.load(str(tmp_path / 'y.pt')).double()
        assert float((got - ref).abs().max()) <= 5e-6 * float(ref.abs().max())


def test_image_batch_refused():
    m = _model(8)
    img, acts = _inputs(5, 8)
    pm = PlanningModule(m)
    two = img.expand(2, -1, -1, -1)
    with torch.no_grad():
        with pytest.raises(RuntimeError, match='image batch of 2'):
            pm(two, acts)
        with pytest.raises(ValueError, match='image batch must be 1, got 2'):
            pm.forward_aten(two, acts)
        with warnings.catch_warnings():
            warnings.filterwarnings('ignore', category=torch.jit.TracerWarning)
            traced = torch.jit.trace(pm, (img, acts), check_trace=False)
        with pytest.raises(RuntimeError, match='image batch of 2'):
            traced(two, acts)


def test_ops_library_not_found_says_what_to_do(monkeypatch):
    monkeypatch.delenv(planning_module.OPS_LIBRARY_ENV, raising=False)
    monkeypatch.setenv('CMAKE_PREFIX_PATH', '')
    monkeypatch.setenv('LD_LIBRARY_PATH', '')
    with pytest.raises(FileNotFoundError, match=r'libbadgr_planner_ops\.so.*scripts/build'):
        planning_module.ops_library_path()
    monkeypatch.setenv(planning_module.OPS_LIBRARY_ENV, '/nonexistent/libbadgr_planner_ops.so')
    with pytest.raises(FileNotFoundError, match='no such file'):
        planning_module.ops_library_path()


def test_exported_module_matches_eager_at_the_planners_n(tmp_path):
    # the file the planner loads, optimised as the planner does, at N 4096 and H 12 (the shipped model's)
    m = _model(12, seed=3)
    worst = export_torchscript(m, str(tmp_path), trace_n=64)
    assert worst <= 1e-5
    with warnings.catch_warnings():
        warnings.filterwarnings('ignore', category=DeprecationWarning)
        loaded = load_for_inference(str(tmp_path / 'model.pt'))
    img, acts = _inputs(4096, 12, seed=4)
    with torch.no_grad():
        for _ in range(2):
            got = loaded(img, acts)
        assert _max_diff(got, ShippedModel(m)(img, acts)) <= 1e-5
    # the trace holds no oneDNN LSTM: the per-sequence part is the planner's one operator
    graph = str(torch.jit.load(str(tmp_path / 'model.pt')).graph)
    assert 'aten::lstm' not in graph and graph.count('badgr::action_lstm') == 1
