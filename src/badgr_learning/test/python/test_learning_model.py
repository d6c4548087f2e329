"""The model: layer shapes, losses, TorchScript == eager, model.json, overfitting a tiny dataset."""

import json
import os
import zipfile

import numpy as np
import pytest
import torch

from learning_fixtures import LIMITS, default_model, write_h5

from badgr_learning.dataset import WindowDataset
from badgr_learning.model import (BadgrModel, ModelConfig, export_torchscript, load_for_inference,
                                  load_metadata_checked, losses)


def _acts(n, h=8, seed=0):
    g = torch.Generator().manual_seed(seed)
    r = torch.rand(n, h, 2, generator=g)
    return torch.stack([0.75 + 0.5 * r[..., 0], -1 + 2 * r[..., 1]], -1)


def test_architecture_shapes():
    torch.manual_seed(0)
    m = default_model()
    # 96x128 -> conv 5/2: 46x62 -> 3/2: 22x30 -> 3/2: 10x14; 64 * 10 * 14 = 8960 features
    assert m.fc1.in_features == 8960 and m.fc1.out_features == 256
    assert (m.fc2.out_features, m.fc3.out_features, m.fc4.out_features) == (128, 128, 128)
    assert m.lstm.hidden_size == 64 and m.lstm.input_size == 16
    assert (m.act1.out_features, m.act2.out_features, m.head1.out_features) == (16, 16, 32)
    img = torch.randint(0, 256, (1, 96, 128, 3), dtype=torch.uint8)
    c, b, p = m(img, _acts(5))
    assert c.shape == (5, 8) and b.shape == (5, 8) and p.shape == (5, 8, 2)
    # the CNN runs once and is broadcast: same result as feeding the image 5 times
    c2, _, p2 = m(img.expand(5, -1, -1, -1), _acts(5))
    torch.testing.assert_close(c, c2)
    torch.testing.assert_close(p, p2)
    # identical action sequences give identical outputs; the image matters
    a = _acts(1).expand(3, -1, -1)
    c3, _, _ = m(img, a)
    torch.testing.assert_close(c3[0], c3[2])
    c4, _, _ = m(torch.zeros_like(img), a)
    assert (c4 - c3).abs().max() > 1e-6


def test_built_from_a_config_only(tmp_path):
    # no second default: without a ModelConfig the model refuses; a training config and the model.json
    # exported from it build the same shape (96x128 -> fc1 8960 inputs, H 8, 0.75..1.25 m/s, -1..1 rad/s)
    with pytest.raises(TypeError, match='ModelConfig'):
        BadgrModel()
    with pytest.raises(TypeError, match='ModelConfig'):
        BadgrModel({'image_height': 96})
    with pytest.raises(ValueError, match='no image_width, action_high'):
        ModelConfig.from_dict({'image_height': 96, 'horizon': 8, 'action_low': [0, 0]})
    m = default_model()
    assert m.config == ModelConfig(96, 128, 8, (0.75, -1.0), (1.25, 1.0))
    export_torchscript(m, str(tmp_path), trace_n=4)
    meta = json.load(open(os.path.join(str(tmp_path), 'model.json')))
    again = BadgrModel.from_config(meta)
    assert again.config == m.config and again.fc1.in_features == 8960
    # mid (0.75 + 1.25) / 2 = 1.0, half (1.25 - 0.75) / 2 = 0.25; angular mid 0, half 1
    assert again.action_mid.tolist() == [1.0, 0.0] and again.action_half.tolist() == [0.25, 1.0]


def test_loss_masks_and_weights():
    coll = torch.zeros(1, 2)       # logits 0 -> p 0.5 -> BCE ln 2 = 0.6931 for either label
    bump = torch.zeros(1, 2)
    pos = torch.zeros(1, 2, 2)
    batch = {'collision': torch.tensor([[1.0, 0.0]]), 'collision_mask': torch.tensor([[1.0, 1.0]]),
             'bumpy': torch.tensor([[1.0, 0.0]]), 'bumpy_mask': torch.tensor([[1.0, 0.0]]),
             'position': torch.tensor([[[3.0, 4.0], [100.0, 0.0]]]),
             'position_mask': torch.tensor([[1.0, 0.0]])}
    total, parts = losses((coll, bump, pos), batch, {'collision': 2.0, 'bumpy': 1.0, 'position': 1.0}, 0.2)
    assert parts['collision'].item() == pytest.approx(np.log(2))
    # bumpy: only step 0 (a positive) counts; pos_weight 0.2 scales it: 0.2 ln 2
    assert parts['bumpy'].item() == pytest.approx(0.2 * np.log(2))
    # position: 0.5 * (3^2 + 4^2) = 12.5; the masked 100 m error is ignored
    assert parts['position'].item() == pytest.approx(12.5)
    assert total.item() == pytest.approx(2 * np.log(2) + 0.2 * np.log(2) + 12.5)


def test_torchscript_matches_eager_and_metadata(tmp_path):
    torch.manual_seed(1)
    m = default_model().eval()
    out = str(tmp_path / 'run')
    worst = export_torchscript(m, out, config={'steps': 1}, manifest_sha256='ab' * 32, trace_n=64)
    assert worst < 1e-5
    # no trace source ranges (they name this machine's paths) in the file; code and weights are there
    names = zipfile.ZipFile(os.path.join(out, 'model.pt')).namelist()
    assert not [n for n in names if n.endswith('.debug_pkl')], names
    assert any('/code/' in n for n in names) and any('/constants/' in n for n in names), names
    img = torch.randint(0, 256, (1, 96, 128, 3), dtype=torch.uint8)
    plain = torch.jit.load(os.path.join(out, 'model.pt'))
    ts = load_for_inference(os.path.join(out, 'model.pt'))
    for n, ts in ((1, plain), (7, plain), (1, ts), (7, ts), (300, ts)):
        a = _acts(n, seed=n)
        with torch.no_grad():
            got = ts(img, a)
            got = ts(img, a)
            c, b, p = m(img, a)
        assert got[0].shape == (n, 8) and got[2].shape == (n, 8, 2)
        torch.testing.assert_close(got[0], torch.sigmoid(c), atol=1e-5, rtol=0)
        torch.testing.assert_close(got[1], torch.sigmoid(b), atol=1e-5, rtol=0)
        torch.testing.assert_close(got[2], p, atol=1e-5, rtol=0)
    meta = json.load(open(os.path.join(out, 'model.json')))
    expect = {'format': 'badgr-model', 'version': 1, 'image_height': 96, 'image_width': 128,
              'image_channels': 3, 'image_encoding': 'rgb8', 'horizon': 8, 'dt': 0.25,
              'action_names': ['linear', 'angular'], 'action_low': [0.75, -1.0], 'action_high': [1.25, 1.0],
              'outputs': ['collision_prob', 'bumpy_prob', 'position'],
              'dataset_manifest_sha256': 'ab' * 32, 'torch_version': torch.__version__}
    for k, v in expect.items():
        assert meta[k] == v, k
    assert meta['config'] == {'steps': 1} and meta['created']
    load_metadata_checked(os.path.join(out, 'model.json'), {'horizon': 8, 'dt': 0.25})
    with pytest.raises(ValueError, match='horizon'):
        load_metadata_checked(os.path.join(out, 'model.json'), {'horizon': 10})


@pytest.fixture
def one_thread():
    # 2 OpenMP threads on a busy 2-core machine run 5-10x slower than one (spin waits)
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


def test_overfits_tiny_dataset(tmp_path, one_thread):
    # 2 episodes x 6 steps: images differ per episode (dark / bright), episode 0 ends in a collision and
    # is bumpy throughout. 12 windows, full batch, Adam lr 3e-3 (not the training default: this checks
    # the model can fit, not the schedule).
    torch.manual_seed(0)
    ep0 = {'collision': [0] * 5 + [1], 'angular': list(np.linspace(-0.8, 0.8, 6)), 'bumpy': [1] * 6}
    ep1 = {'collision': [0] * 6, 'angular': list(np.linspace(0.5, -0.5, 6)), 'x': list(np.arange(6) * 0.3)}
    p = write_h5(str(tmp_path / 'a.h5'), [ep0, ep1], image_fill=lambda i: 30 if i < 6 else 220)
    ds = WindowDataset([p], horizon=8, **LIMITS)
    fixed = [ds[i] for i in range(len(ds))]          # one fixed random fill after done
    batch = {k: torch.stack([f[k] for f in fixed]) for k in fixed[0]}
    m = default_model()
    opt = torch.optim.Adam(m.parameters(), lr=3e-3)
    w = {'collision': 2.0, 'bumpy': 1.0, 'position': 1.0}
    first = None
    for it in range(80):
        loss, _ = losses(m(batch['image'], batch['actions']), batch, w, 0.2)
        first = loss.item() if first is None else first
        opt.zero_grad()
        loss.backward()
        opt.step()
    last = losses(m(batch['image'], batch['actions']), batch, w, 0.2)[0].item()
    # measured: 2.04 -> 0.07 (29x) after 80 steps; require at least 10x
    assert last < first / 10, (first, last)
