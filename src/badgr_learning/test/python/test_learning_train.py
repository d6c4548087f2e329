"""Training: config defaults, metrics, a short run end to end, resume, --init, DDP with 2 gloo processes."""

import csv
import hashlib
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch
import yaml
from learning_fixtures import tiny_train_config

from badgr_learning import train as T
from badgr_learning.profile import DEFAULT_ROBOT, ProfileError, action_limits, load_profile
from badgr_learning.settings import ExportSettings

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.join(HERE, '..', '..')


def test_yaml_defaults_equal_code_defaults():
    with open(os.path.join(PKG, 'config', 'train.yaml')) as f:
        assert yaml.safe_load(f) == T.DEFAULTS
    cfg = T.load_config()
    assert cfg['lr'] == 1e-4 and cfg['batch_size'] == 32 and cfg['loss_weights']['collision'] == 2.0


def test_model_keys_from_export_settings_and_the_profile(tmp_path):
    # train.yaml leaves the image size and the limits null: load_config takes export's stored size and
    # the default robot profile's (sim) linear_min/max_mps and angular_min/max_radps
    cfg = T.load_config()
    export = ExportSettings()
    assert (cfg['image_height'], cfg['image_width']) == (export.image_height, export.image_width) == (96, 128)
    sim = load_profile(DEFAULT_ROBOT)
    assert cfg['action_low'] == [sim['linear_min_mps'], sim['angular_min_radps']] == [0.75, -1.0]
    assert cfg['action_high'] == [sim['linear_max_mps'], sim['angular_max_radps']] == [1.25, 1.0]
    # a config's own values win, key by key
    p = tmp_path / 'c.yaml'
    p.write_text('image_width: 160\naction_high: [1.5, 1.0]\n')
    cfg = T.load_config(str(p))
    assert (cfg['image_height'], cfg['image_width']) == (96, 160)
    assert cfg['action_low'] == [0.75, -1.0] and cfg['action_high'] == [1.5, 1.0]
    with pytest.raises(ProfileError, match='linear_max_mps, angular_max_radps'):
        action_limits({'name': 'half', 'linear_min_mps': 0.5, 'angular_min_radps': -0.5})


def test_bad_config_is_an_error(tmp_path):
    p = tmp_path / 'c.yaml'
    p.write_text('learning_rate: 0.1\n')
    with pytest.raises(ValueError, match='learning_rate'):
        T.load_config(str(p))
    with pytest.raises(ValueError):
        T.load_config(overrides={'loss_weights': {'collison': 1.0}})
    with pytest.raises(ValueError):
        T.load_config(overrides={'batch_size': 0})
    assert T.main(['--data', str(tmp_path), '--out', str(tmp_path / 'r'), '--config', str(p)]) == 2


def test_configs_are_layered_later_files_win(tmp_path):
    base, top = tmp_path / 'base.yaml', tmp_path / 'top.yaml'
    base.write_text('steps: 700\nlr: 0.001\nloss_weights: {position: 5.0}\n')
    top.write_text('steps: 300\nloss_weights: {bumpy: 0.5}\n')
    cfg = T.load_config([str(base), str(top)], {'batch_size': 8})
    assert (cfg['steps'], cfg['lr'], cfg['batch_size']) == (300, 0.001, 8)
    # loss weights merge key by key across layers; the rest keep the code's defaults
    assert cfg['loss_weights'] == dict(T.DEFAULTS['loss_weights'], position=5.0, bumpy=0.5)
    bad = tmp_path / 'bad.yaml'
    bad.write_text('stepz: 1\n')
    with pytest.raises(ValueError, match='stepz'):
        T.load_config([str(base), str(bad)])


def test_auc_and_dead_reckoning_by_hand():
    # positives 0.35, 0.8 vs negatives 0.1, 0.4: pairs won 0.35>0.1, 0.8>0.1, 0.8>0.4 -> 3 / 4
    assert T.auc([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1]) == pytest.approx(0.75)
    assert T.auc([0.5, 0.5], [0, 1]) == pytest.approx(0.5)       # a tie counts half
    assert np.isnan(T.auc([0.1, 0.2], [1, 1]))
    # 1 m/s straight for 2 steps of 0.25 s -> x 0.25, 0.5; then turning 2 rad/s: heading 0.5 rad after
    # step 2, so step 3 moves 0.25 (cos 0.5, sin 0.5) = (0.2194, 0.1199)
    p = T.unicycle(np.array([[[1.0, 0.0], [1.0, 2.0], [1.0, 0.0]]]), 0.25)
    np.testing.assert_allclose(p[0], [[0.25, 0], [0.5, 0], [0.5 + 0.2194, 0.1199]], atol=1e-4)


def _cfg(tmp_path, **kw):
    p = tmp_path / 'cfg.yaml'
    p.write_text(yaml.safe_dump(tiny_train_config(**kw)))
    return str(p)


def test_short_run_writes_everything_and_resumes(tmp_path, data_dir):
    run = str(tmp_path / 'run')
    assert T.main(['--data', data_dir, '--out', run, '--config', _cfg(tmp_path)]) == 0
    for f in ('model.pt', 'model.json', 'model_state.pt', 'metrics.json', 'log.csv', 'learning_curves.png',
              'config.yaml', 'checkpoints/last.pt'):
        assert os.path.exists(os.path.join(run, f)), f
    assert os.listdir(os.path.join(run, 'tensorboard'))
    meta = json.load(open(os.path.join(run, 'model.json')))
    sha = hashlib.sha256(open(os.path.join(data_dir, 'manifest.json'), 'rb').read()).hexdigest()
    assert meta['dataset_manifest_sha256'] == sha
    assert meta['config']['steps'] == 4
    m = json.load(open(os.path.join(run, 'metrics.json')))
    assert m['step'] == 4 and m['split'] == 'holdout'
    assert len(m['holdout_files']) == 1 and len(m['train_files']) == 1
    for k in ('accuracy', 'auc', 'constant_accuracy', 'balanced_accuracy'):
        assert k in m['collision'] and k in m['bumpy']
    assert m['position']['mean_error_m'] >= 0
    rows = list(csv.DictReader(open(os.path.join(run, 'log.csv'))))
    assert [int(r['step']) for r in rows if r['split'] == 'train'] == [1, 2, 3, 4]
    assert [int(r['step']) for r in rows if r['split'] == 'holdout'] == [2, 4]
    # resume: continues at step 4 up to 6
    assert T.main(['--data', data_dir, '--out', run, '--config', _cfg(tmp_path, steps=6), '--resume']) == 0
    rows = list(csv.DictReader(open(os.path.join(run, 'log.csv'))))
    assert [int(r['step']) for r in rows if r['split'] == 'train'] == [1, 2, 3, 4, 5, 6]
    assert json.load(open(os.path.join(run, 'metrics.json')))['step'] == 6
    # --init with 0 steps: the exported weights are exactly the initial ones
    run2 = str(tmp_path / 'run2')
    assert T.main(['--data', data_dir, '--out', run2, '--config', _cfg(tmp_path, steps=0),
                   '--init', os.path.join(run, 'model.pt')]) == 0
    a = torch.load(os.path.join(run, 'model_state.pt'), weights_only=True)
    b = torch.load(os.path.join(run2, 'model_state.pt'), weights_only=True)
    for k in a:
        torch.testing.assert_close(a[k], b[k])
    # a missing --init is a clear error
    assert T.main(['--data', data_dir, '--out', run2, '--config', _cfg(tmp_path),
                   '--init', str(tmp_path / 'nope')]) == 2


def test_bf16_autocast_is_refused_where_the_cpu_would_emulate_it(tmp_path, data_dir, capsys):
    from badgr_learning import cpu
    # an AVX2-only CPU (this project's 2-core EPYC): no avx512_bf16, no amx_bf16
    avx2 = {'avx', 'avx2', 'fma', 'f16c'}
    assert not cpu.native_bf16(avx2)
    assert cpu.native_bf16(avx2 | {'avx512_bf16'}) and cpu.native_bf16(avx2 | {'amx_bf16'})
    with pytest.raises(RuntimeError, match='no avx512_bf16 or amx_bf16 flag'):
        cpu.require_native_bf16(avx2)
    cpu.require_native_bf16({'amx_bf16'})  # native: no error
    if cpu.native_bf16():
        pytest.skip('this CPU has native bf16: train accepts bf16_autocast')
    run = str(tmp_path / 'bf16')
    assert T.main(['--data', data_dir, '--out', run, '--config', _cfg(tmp_path, bf16_autocast=True)]) == 2
    err = capsys.readouterr().err
    assert 'train: error: bf16_autocast' in err and 'avx512_bf16' in err
    assert not os.path.exists(os.path.join(run, 'model.pt'))


def test_bf16_autocast_trains_in_bf16_and_exports_fp32(tmp_path, data_dir, monkeypatch):
    # the arithmetic is the same where bf16 is emulated (only slower): the CPU check is passed here
    monkeypatch.setattr(T, 'require_native_bf16', lambda flags=None: None)

    def first_loss(run, bf16):
        cfg = _cfg(tmp_path, steps=3, bf16_autocast=bf16)
        assert T.main(['--data', data_dir, '--out', run, '--config', cfg]) == 0
        rows = [r for r in csv.DictReader(open(os.path.join(run, 'log.csv'))) if r['split'] == 'train']
        return float(rows[0]['loss'])
    fp32 = first_loss(str(tmp_path / 'fp32'), False)
    run = str(tmp_path / 'bf16')
    bf16 = first_loss(run, True)
    # the same seed and windows: the first step's loss is the same up to bf16's rounding, and not identical
    assert bf16 != fp32
    assert bf16 == pytest.approx(fp32, rel=0.02)
    state = torch.load(os.path.join(run, 'model_state.pt'), weights_only=True)
    assert all(v.dtype == torch.float32 for v in state.values() if v.is_floating_point())
    m = json.load(open(os.path.join(run, 'metrics.json')))
    assert m['step'] == 3 and np.isfinite(m['loss'])
    assert json.load(open(os.path.join(run, 'model.json')))['config']['bf16_autocast'] is True


def test_ddp_two_gloo_processes(tmp_path, data_dir):
    run = str(tmp_path / 'ddp')
    env = dict(os.environ, OMP_NUM_THREADS='1', PYTHONPATH=os.pathsep.join(sys.path))
    node = os.path.join(PKG, 'nodes', 'train')
    cmd = [sys.executable, '-m', 'torch.distributed.run', '--standalone', '--nproc_per_node=2', node,
           '--data', data_dir, '--out', run, '--config', _cfg(tmp_path, steps=2, eval_every=2)]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-4000:]
    m = json.load(open(os.path.join(run, 'metrics.json')))
    assert m['step'] == 2
    rows = list(csv.DictReader(open(os.path.join(run, 'log.csv'))))
    assert [int(x['step']) for x in rows if x['split'] == 'train'] == [1, 2]   # rank 0 logs alone
    assert os.path.exists(os.path.join(run, 'model.pt'))


def test_keep_best_exports_the_lowest_holdout_loss(tmp_path, data_dir):
    # eval every step: best.pt follows the minimum of the holdout loss column of log.csv, and with
    # keep_best the exported weights are those of that step, not of the last one
    run = str(tmp_path / 'run')
    cfg = _cfg(tmp_path, steps=6, eval_every=1, checkpoint_every=3, keep_best=True, lr=3e-2)
    assert T.main(['--data', data_dir, '--out', run, '--config', cfg]) == 0
    rows = [r for r in csv.DictReader(open(os.path.join(run, 'log.csv'))) if r['split'] == 'holdout']
    losses = {int(r['step']): float(r['loss']) for r in rows}
    assert sorted(losses) == [1, 2, 3, 4, 5, 6]
    best_step = min(losses, key=losses.get)
    # lr 3e-2 overshoots on this tiny data (seed 0: minimum at step 4, then up), so best != last
    assert best_step < 6, losses
    best = torch.load(os.path.join(run, 'checkpoints', 'best.pt'), weights_only=True)
    assert best['step'] == best_step
    assert best['holdout_loss'] == pytest.approx(losses[best_step])
    m = json.load(open(os.path.join(run, 'metrics.json')))
    assert m['best_step'] == best_step and m['step'] == best_step and m['last_step'] == 6
    assert m['loss'] == pytest.approx(losses[best_step], rel=1e-5)
    assert m['last_step_loss'] == pytest.approx(losses[6], rel=1e-5)
    exported = torch.load(os.path.join(run, 'model_state.pt'), weights_only=True)
    for k in exported:
        torch.testing.assert_close(exported[k], best['model'][k])
    last = torch.load(os.path.join(run, 'checkpoints', 'last.pt'), weights_only=False)
    assert last['step'] == 6
    assert any(not torch.equal(exported[k], last['model'][k]) for k in exported)
    # without keep_best the last weights are exported (best.pt is still written)
    run2 = str(tmp_path / 'run2')
    assert T.main(['--data', data_dir, '--out', run2, '--config',
                   _cfg(tmp_path, steps=6, eval_every=1, lr=3e-3)]) == 0
    m2 = json.load(open(os.path.join(run2, 'metrics.json')))
    assert m2['step'] == 6 and m2['last_step'] == 6
    assert os.path.exists(os.path.join(run2, 'checkpoints', 'best.pt'))


def test_balance_bumpy_trains_each_head_on_its_own_stream(tmp_path, data_dir, monkeypatch):
    # balance_bumpy: the trainer draws through HeadBalancedSampler; every batch holds both streams, and the
    # losses see only their own stream's windows (the bumpy stream's collision and position masked)
    seen = []
    real = T.HeadBalancedSampler

    class Spy(real):
        def __iter__(self):
            out = list(super().__iter__())
            seen.extend(k for _, k in out)
            return iter(out)

    monkeypatch.setattr(T, 'HeadBalancedSampler', Spy)
    out = tmp_path / 'run'
    cfg = _cfg(tmp_path, balance_bumpy=True)
    assert T.main(['--data', data_dir, '--out', str(out), '--config', cfg]) == 0
    assert seen and 0.2 < np.mean(seen) < 0.8
    with open(out / 'model.json') as f:
        assert json.load(f)['config']['balance_bumpy'] is True


def test_training_flushes_denormals_and_restores(monkeypatch):
    # 1e-39 is a float32 denormal (smallest normal 1.18e-38): flushed to 0 inside training only
    def tiny():
        return float(torch.tensor([1e-39], dtype=torch.float32) * 1.0)

    if not torch.set_flush_denormal(True):
        pytest.skip('this CPU cannot flush denormals')
    torch.set_flush_denormal(False)
    assert tiny() > 0
    monkeypatch.setattr(T, '_train', lambda *a: (np.finfo(np.float32).smallest_subnormal, tiny())[1])
    import warnings
    if isinstance(getattr(np.finfo, '_finfo_cache', None), dict):
        monkeypatch.setattr(np.finfo, '_finfo_cache', {})  # as in a fresh process (numpy 1.24)
    with warnings.catch_warnings():
        warnings.simplefilter('error')  # numpy's limits were cached before flushing: no warning
        assert T.train('data', 'out', {}) == 0.0
    assert tiny() > 0
