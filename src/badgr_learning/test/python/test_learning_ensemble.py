"""ensemble: training seeds' models as one model.pt. Its outputs are the members' own mean (and mean + K std
for the collision) within 1e-5; a member whose contract is not the others' is one error naming the field and
both values; the C++ planner (badgr_planner_replay) loads it and plans with it as the Python reference
does."""

import json
import os
import subprocess
import tempfile

import numpy as np
import pytest
import torch

from badgr_learning import ensemble, planning_module
from badgr_learning.ensemble import EnsembleError, build_ensemble
from badgr_learning.fileio import sha256_file
from badgr_learning.model import BadgrModel, ModelConfig, export_torchscript, load_for_inference

from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))
# small members (the CNN on 40x56 images, H 5): each exports in well under a second
SMALL = ModelConfig(40, 56, 5, (0.75, -1.0), (1.25, 1.0))


@pytest.fixture(autouse=True, scope='module')
def _ops():
    planning_module.load_ops()


def _member(d, seed, config=SMALL, **meta):
    """A random-weight model exported as train does (model.pt + model.json in d), its model.json patched
    with `meta`; weights scaled up so the members' probabilities spread over (0, 1) and disagree."""
    torch.manual_seed(seed)
    m = BadgrModel(config).eval()
    with torch.no_grad():
        for p in list(m.head1.parameters()) + list(m.head2.parameters()) + list(m.lstm.parameters()):
            p.mul_(3.0)
    export_torchscript(m, str(d), config={'seed': seed, 'steps': 10}, trace_n=8)
    if meta:
        path = os.path.join(str(d), 'model.json')
        with open(path) as f:
            js = json.load(f)
        js.update(meta)
        with open(path, 'w') as f:
            json.dump(js, f)
    return os.path.join(str(d), 'model.pt')


@pytest.fixture(scope='module')
def members(tmp_path_factory):
    root = tmp_path_factory.mktemp('members')
    return [_member(root / ('seed_%d' % s), s) for s in range(3)]


def _inputs(n, seed, config=SMALL):
    g = torch.Generator().manual_seed(seed)
    img = torch.randint(0, 256, (1, config.image_height, config.image_width, 3), dtype=torch.uint8,
                        generator=g)
    r = torch.rand(n, config.horizon, 2, generator=g)
    return img, torch.stack([0.75 + 0.5 * r[..., 0], -1 + 2 * r[..., 1]], -1)


def _member_outputs(paths, img, a):
    """Each member's own outputs (model.pt loaded as the planner loads it), as float64 numpy [M, ...]."""
    outs = []
    for p in paths:
        m = load_for_inference(p)
        with torch.no_grad():
            m(img, a)
            outs.append([x.double().numpy() for x in m(img, a)])
    return [np.stack([o[i] for o in outs]) for i in range(3)]


@pytest.mark.parametrize('caution', [0.0, 1.5, 5.0])
def test_outputs_are_the_members_mean_and_caution(tmp_path, members, caution):
    out = str(tmp_path / 'ens')
    worst = build_ensemble(members, out, caution=caution)
    assert worst < 1e-5
    ens = load_for_inference(os.path.join(out, 'model.pt'))
    for n, seed in ((1, 3), (37, 4), (300, 5)):
        img, a = _inputs(n, seed)
        with torch.no_grad():
            ens(img, a)
            got = ens(img, a)
        c, b, p = _member_outputs(members, img, a)
        # by hand: mean over the members; the collision + K times their sample std (n - 1), clamped
        mean_c = c.sum(0) / 3
        std_c = np.sqrt(((c - mean_c) ** 2).sum(0) / 2)
        want_c = np.clip(mean_c + caution * std_c, 0.0, 1.0)
        assert [x.shape for x in got] == [(n, 5), (n, 5), (n, 5, 2)]
        assert all(x.dtype == torch.float32 for x in got)
        np.testing.assert_allclose(got[0].numpy(), want_c, atol=1e-5, rtol=0)
        np.testing.assert_allclose(got[1].numpy(), b.sum(0) / 3, atol=1e-5, rtol=0)
        np.testing.assert_allclose(got[2].numpy(), p.sum(0) / 3, atol=1e-5, rtol=0)
        # not a degenerate case: the members disagree, and the mean is none of them
        assert std_c.max() > 0.02 and np.abs(p - p.mean(0)).max() > 1e-3
        if caution == 5.0 and n > 1:   # the clamp is reached, not everywhere
            assert (got[0].numpy() == 1.0).any() and (want_c < 1.0).any()
        if caution > 0 and n > 1:       # caution raises the collision where the members disagree, and only it
            assert (got[0].numpy() > mean_c + 1e-3).any()


def test_model_json_records_the_members(tmp_path, members):
    for i, p in enumerate(members):   # train's metrics.json beside two of the three members
        if i < 2:
            with open(os.path.join(os.path.dirname(p), 'metrics.json'), 'w') as f:
                json.dump({'step': 10 + i, 'split': 'holdout', 'loss': 0.5 - i / 10,
                           'collision': {'auc': 0.9 + i / 100}, 'bumpy': {'auc': 0.8},
                           'position': {'mean_error_m': 0.1}}, f)
    try:
        out = str(tmp_path / 'ens')
        build_ensemble(members, out, caution=2.0)
        meta = json.load(open(os.path.join(out, 'model.json')))
        single = json.load(open(os.path.join(os.path.dirname(members[0]), 'model.json')))
        for k in ensemble.CONTRACT_KEYS + ('format',):
            assert meta[k] == single.get(k, meta[k]), k
        assert meta['camera'] == {'model': 'pinhole'}
        assert meta['ensemble'] == 3 and meta['caution'] == 2.0
        assert [m['model_sha256'] for m in meta['members']] == [sha256_file(p) for p in members]
        # the config the members share, and each member's own (their seeds)
        assert meta['config'] == {'steps': 10}
        assert [m['config'] for m in meta['members']] == [{'seed': 0}, {'seed': 1}, {'seed': 2}]
        # relative to the output folder: no machine paths in a shippable model.json
        for m, p in zip(meta['members'], members):
            assert not os.path.isabs(m['model'])
            assert os.path.normpath(os.path.join(out, m['model'])) == os.path.normpath(p)
        assert [m['metrics'] and m['metrics']['collision_auc'] for m in meta['members']] == [0.9, 0.91, None]
        mm = json.load(open(os.path.join(out, 'member_metrics.json')))
        assert mm['ensemble'] == 3
        assert [m['metrics'] and m['metrics']['step'] for m in mm['members']] == [10, 11, None]
    finally:
        for p in members[:2]:
            os.remove(os.path.join(os.path.dirname(p), 'metrics.json'))


def test_a_seeds_folder_is_its_seeds(tmp_path, members):
    # members sit in seed_0..2 of one folder, as `train --seeds 0,1,2` leaves them
    root = os.path.dirname(os.path.dirname(members[0]))
    assert ensemble.member_paths(root) == members
    out = str(tmp_path / 'ens')
    build_ensemble([root], out)
    assert json.load(open(os.path.join(out, 'model.json')))['ensemble'] == 3


@pytest.mark.parametrize('field, meta, config, message', [
    ('horizon', {}, ModelConfig(40, 56, 7, (0.75, -1.0), (1.25, 1.0)), 'horizon: 5 in .*, 7 in '),
    ('image', {}, ModelConfig(48, 56, 5, (0.75, -1.0), (1.25, 1.0)), 'image_height: 40 in .*, 48 in '),
    ('limits', {}, ModelConfig(40, 56, 5, (0.75, -1.0), (1.5, 1.0)),
     r'action_high: \[1.25, 1.0\] in .*, \[1.5, 1.0\] in '),
    ('dt', {'dt': 0.2}, SMALL, 'dt: 0.25 in .*, 0.2 in '),
    ('camera', {'camera': {'model': 'fisheye', 'fov_deg': 170.0}}, SMALL,
     r"camera: \{'model': 'pinhole'\} in .*, \{.*'fisheye'.*\} in "),
    ('encoding', {'image_encoding': 'bgr8'}, SMALL, "image_encoding: 'rgb8' in .*, 'bgr8' in "),
])
def test_contract_mismatch_is_one_error_naming_both(tmp_path, members, field, meta, config, message):
    odd = _member(tmp_path / 'odd', 7, config, **meta)
    out = str(tmp_path / 'ens')
    with pytest.raises(EnsembleError, match='members disagree on ' + message) as e:
        build_ensemble(members[:2] + [odd], out)
    assert odd in str(e.value) and members[0] in str(e.value)
    assert not os.path.exists(os.path.join(out, 'model.pt'))


def test_refusals_and_the_cli(tmp_path, members, capsys):
    with pytest.raises(EnsembleError, match='2 or more'):
        build_ensemble(members[:1], str(tmp_path / 'one'))
    with pytest.raises(EnsembleError, match='no such model.pt'):
        build_ensemble([members[0], str(tmp_path / 'missing')], str(tmp_path / 'x'))
    bare = tmp_path / 'bare'
    bare.mkdir()
    torch.jit.save(torch.jit.load(members[0]), str(bare / 'model.pt'))
    with pytest.raises(EnsembleError, match='no model.json beside it'):
        build_ensemble([members[0], str(bare / 'model.pt')], str(tmp_path / 'x'))
    with pytest.raises(EnsembleError, match='caution must be'):
        build_ensemble(members[:2], str(tmp_path / 'x'), caution=-1.0)
    # writing over a member is refused, an existing ensemble replaced only with force
    with pytest.raises(EnsembleError, match='holds member'):
        build_ensemble(members[:2], os.path.dirname(members[0]), force=True)
    node = load_executable(os.path.join(HERE, '..', '..', 'nodes', 'ensemble'), 'ensemble_node')
    out = str(tmp_path / 'cli')
    assert node.main(['--model', members[0], members[1], '--model', members[2], '--caution', '0.5',
                      '--out', out]) == 0
    assert '3 members, caution 0.5' in capsys.readouterr().out
    assert node.main(['--model'] + members + ['--out', out]) == 2
    assert 'exists: another --out, or --force' in capsys.readouterr().err
    assert node.main(['--model'] + members[:2] + ['--out', out, '--force']) == 0
    assert json.load(open(os.path.join(out, 'model.json')))['ensemble'] == 2
    # an ensemble is not a member (pass its members)
    assert node.main(['--model', out, members[2], '--out', str(tmp_path / 'nested')]) == 2
    assert 'is itself an ensemble of 2 models' in capsys.readouterr().err


def test_the_cpp_planner_plans_with_it_as_the_reference_does(tmp_path, members):
    """badgr_planner_replay (the C++ core: TorchModel loads model.pt, checks model.json, optimises it for
    inference) takes one planning step with the ensemble; the Python reference planner, from the same noise
    with the same model.pt, chooses the same actions and the same update."""
    from badgr_planner.reference import ReferencePlanner
    from badgr_planner.tools import find_tool
    out = str(tmp_path / 'ens')
    build_ensemble(members, out, caution=1.0)
    model_path = os.path.join(out, 'model.pt')
    N, H = 256, SMALL.horizon
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (SMALL.image_height, SMALL.image_width, 3), dtype=np.uint8)
    eps = rng.standard_normal((N, H, 2)).astype(np.float32)
    mean = np.stack([np.full(H, 0.8), np.linspace(-0.5, 0.7, H)], 1).astype(np.float32)
    with tempfile.TemporaryDirectory() as d:
        for name, arr in (('img.u8', img), ('eps.f32', eps), ('mean.f32', mean)):
            arr.tofile(os.path.join(d, name))
        res = subprocess.run([find_tool('badgr_planner_replay'), '--model', model_path,
                              '--image', os.path.join(d, 'img.u8'), '--eps', os.path.join(d, 'eps.f32'),
                              '--mean', os.path.join(d, 'mean.f32'), '--out', os.path.join(d, 'out.f32'),
                              '--samples', str(N), '--goal_x', '6', '--goal_y', '2', '--gamma', '20',
                              '--alpha_pos', '1.5', '--alpha_bumpy', '0.7'],
                             capture_output=True, text=True, timeout=120)
        assert res.returncode == 0, res.stderr
        raw = np.fromfile(os.path.join(d, 'out.f32'), dtype=np.float32)
    cpp_mean, cpp_rewards = raw[:2 * H].reshape(H, 2), raw[2 * H:2 * H + N]
    cpp_actions = raw[2 * H + N:].reshape(N, H, 2)
    p = ReferencePlanner(load_for_inference(model_path), num_samples=N, horizon=H, gamma=20.0, alpha_pos=1.5,
                         alpha_bumpy=0.7)
    p.mean = torch.from_numpy(mean.copy())
    a = p.step(torch.from_numpy(img[None].copy()), (6.0, 2.0), eps=torch.from_numpy(eps))
    np.testing.assert_allclose(cpp_actions, p.actions.numpy(), atol=1e-6)
    np.testing.assert_allclose(cpp_rewards, p.rewards.numpy(), rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(cpp_mean, p.mean.numpy(), atol=1e-4)
    assert abs(float(a[1]) - cpp_mean[0, 1]) < 1e-4
    # not degenerate: the rewards differ between samples (the model's outputs reach the step) and more than
    # one sample counts in the update
    assert float(np.ptp(cpp_rewards)) > 1e-2
    assert float((p.weights > 1e-3).sum()) >= 2


def test_train_init_from_an_ensemble_says_to_fine_tune_a_member(tmp_path, members):
    from badgr_learning.train import load_init_weights
    out = str(tmp_path / 'ens')
    build_ensemble(members, out)
    model = BadgrModel(SMALL)
    for init in (out, os.path.join(out, 'model.pt')):
        with pytest.raises(FileNotFoundError, match=r'an ensemble of 3 models .* fine-tune a member'):
            load_init_weights(model, init)
