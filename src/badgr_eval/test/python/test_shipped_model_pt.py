"""The shipped model.pt is its weights (model_state.pt) under the model.json contract: re-exported with the
planner's faster structure (badgr_learning.planning_module), it gives the eager model's outputs within 1e-5
on random inputs, plain and optimised as the planner loads it, and holds no oneDNN LSTM. The file it
replaced (sha256 1d695b9f..., a trace of the eager forward) gave the eager outputs exactly on the same
weights: the old and new files differ by at most 7.5e-7 on 512 random sequences (measured at the
re-export, models/default/README.md)."""

import json
import os
import warnings

import pytest

torch = pytest.importorskip('torch')
rospkg = pytest.importorskip('rospkg')


@pytest.fixture(scope='module')
def shipped():
    from badgr_learning.model import BadgrModel, ShippedModel
    d = os.path.join(rospkg.RosPack().get_path('badgr_planner'), 'models', 'default')
    with open(os.path.join(d, 'model.json')) as f:
        meta = json.load(f)
    model = BadgrModel.from_config(meta).eval()
    model.load_state_dict(torch.load(os.path.join(d, 'model_state.pt'), map_location='cpu'))
    return d, meta, ShippedModel(model).eval()


def _inputs(meta, n, seed):
    g = torch.Generator().manual_seed(seed)
    img = torch.randint(0, 256, (1, meta['image_height'], meta['image_width'], 3), dtype=torch.uint8,
                        generator=g)
    low, high = torch.tensor(meta['action_low']), torch.tensor(meta['action_high'])
    return img, low + (high - low) * torch.rand(n, meta['horizon'], 2, generator=g)


def test_contract_unchanged(shipped):
    _, meta, _ = shipped
    # the planner's contract: 96x128 RGB, H 12 at dt 0.25 s (3 s), 0.75..1.25 m/s, -1..1 rad/s
    assert (meta['image_height'], meta['image_width'], meta['horizon'], meta['dt']) == (96, 128, 12, 0.25)
    assert (meta['action_low'], meta['action_high']) == ([0.75, -1.0], [1.25, 1.0])


def test_model_pt_is_the_eager_model_of_its_weights(shipped):
    from badgr_learning.model import load_for_inference
    d, meta, eager = shipped
    path = os.path.join(d, 'model.pt')
    with warnings.catch_warnings():
        warnings.filterwarnings('ignore', category=DeprecationWarning)
        plain, optimised = torch.jit.load(path), load_for_inference(path)
    assert 'aten::lstm' not in str(plain.graph)  # the planner's structure, not a trace of nn.LSTM
    for n, seed in ((1, 0), (37, 1), (4096, 2)):
        img, acts = _inputs(meta, n, seed)
        with torch.no_grad():
            ref = eager(img, acts)
            for module in (plain, optimised):
                for _ in range(2):  # the executor specialises on the first runs
                    got = module(img, acts)
                assert [x.shape for x in got] == [(n, 12), (n, 12), (n, 12, 2)]
                assert max(float((x - y).abs().max()) for x, y in zip(got, ref)) <= 1e-5
