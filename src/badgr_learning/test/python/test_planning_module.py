"""PlanningModule (what model.pt runs) gives ShippedModel's outputs: eager, traced, frozen and optimised."""

import math
import warnings

import pytest
import torch

from badgr_learning.model import BadgrModel, ModelConfig, ShippedModel, export_torchscript, load_for_inference
from badgr_learning.planning_module import PlanningModule, _gate_rows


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
@pytest.mark.parametrize('n', [1, 5, 300])
def test_eager_matches_shipped_model(horizon, n):
    m = _model(horizon)
    img, acts = _inputs(n, horizon)
    with torch.no_grad():
        assert _max_diff(PlanningModule(m)(img, acts), ShippedModel(m)(img, acts)) <= 1e-5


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
    # the trace holds no oneDNN LSTM: the step is the module's own GEMMs (one per step) and gates
    assert 'aten::lstm' not in str(torch.jit.load(str(tmp_path / 'model.pt')).graph)
