"""train --seeds: seeds side by side in their own folders, their summary, resumable per seed."""

import csv
import json
import os

import pytest
import torch
import yaml
from learning_fixtures import tiny_train_config

from badgr_learning import seeds as S
from badgr_learning import train as T


def _cfg(tmp_path, **kw):
    p = tmp_path / 'cfg.yaml'
    p.write_text(yaml.safe_dump(tiny_train_config(**kw)))
    return str(p)


def _train_steps(run_dir):
    return [int(r['step']) for r in csv.DictReader(open(os.path.join(run_dir, 'log.csv')))
            if r['split'] == 'train']


def test_parse_seeds():
    assert S.parse_seeds('0,1,2') == [0, 1, 2]
    assert S.parse_seeds('7') == [7]
    for bad in ('', '0,0', '-1', 'a,b'):
        with pytest.raises(ValueError, match='--seeds'):
            S.parse_seeds(bad)


def test_seed_config_is_one_thread_and_the_seed():
    cfg = T.load_config(overrides={'threads': 0, 'progress': True})
    c = S.seed_config(cfg, 2)
    assert (c['seed'], c['threads'], c['progress']) == (2, 1, False)
    assert cfg['seed'] == 0 and cfg['threads'] == 0  # the caller's config is not changed


@pytest.mark.slow  # seven training processes (about a minute)
def test_seeds_side_by_side_summary_skip_and_extend(tmp_path, data_dir):
    out = str(tmp_path / 'runs')
    # 2 steps of seeds 0 and 1, two processes at once
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--steps', '2',
                   '--seeds', '0,1', '--jobs', '2']) == 0
    summary = json.load(open(os.path.join(out, 'seeds.json')))
    assert [(e['seed'], e['status'], e['step']) for e in summary['seeds']] == [
        (0, 'trained', 2), (1, 'trained', 2)]
    for k in (0, 1):
        run = os.path.join(out, 'seed_%d' % k)
        rec = yaml.safe_load(open(os.path.join(run, 'config.yaml')))
        assert (rec['seed'], rec['threads'], rec['steps']) == (k, 1, 2)
        assert _train_steps(run) == [1, 2]
    a, b = summary['seeds']
    # the mean over the two seeds by hand; the sample std of two values is |a - b| / sqrt(2)
    assert summary['spread']['loss']['mean'] == pytest.approx((a['loss'] + b['loss']) / 2)
    assert summary['spread']['loss']['std'] == pytest.approx(abs(a['loss'] - b['loss']) / 2 ** 0.5)
    assert summary['spread']['loss']['n'] == 2 and summary['mean']['seeds'] == [0, 1]
    assert a['model_sha256'] != b['model_sha256']  # other seeds, other weights
    assert summary['failed'] == []

    # seed 0 of --seeds is the run `train` makes with seed 0 and one thread (same weights)
    solo = str(tmp_path / 'solo')
    assert T.main(['--data', data_dir, '--out', solo, '--config', _cfg(tmp_path, steps=2)]) == 0
    w0 = torch.load(os.path.join(out, 'seed_0', 'model_state.pt'), weights_only=True)
    ws = torch.load(os.path.join(solo, 'model_state.pt'), weights_only=True)
    for k in w0:
        torch.testing.assert_close(w0[k], ws[k])

    # 4 steps: both seeds go on from their step-2 checkpoints (weights + Adam state), not from scratch
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--seeds', '0,1']) == 0
    summary = json.load(open(os.path.join(out, 'seeds.json')))
    assert [(e['status'], e['step']) for e in summary['seeds']] == [('trained', 4), ('trained', 4)]
    assert _train_steps(os.path.join(out, 'seed_1')) == [1, 2, 3, 4]

    # a rerun skips finished seeds and trains only the new one
    mtime = os.path.getmtime(os.path.join(out, 'seed_0', 'model.pt'))
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--seeds', '0,1,2']) == 0
    summary = json.load(open(os.path.join(out, 'seeds.json')))
    assert [e['status'] for e in summary['seeds']] == ['skipped', 'skipped', 'trained']
    assert os.path.getmtime(os.path.join(out, 'seed_0', 'model.pt')) == mtime
    assert summary['spread']['loss']['n'] == 3

    # another config in the same folder is refused, naming the key; so is fewer steps than were trained
    assert S.seed_state(os.path.join(out, 'seed_0'), S.seed_config(T.load_config(
        _cfg(tmp_path)), 0)) == 'done'
    with pytest.raises(ValueError, match='lr 0.0001, now 0.001'):
        S.seed_state(os.path.join(out, 'seed_0'), S.seed_config(T.load_config(_cfg(tmp_path, lr=1e-3)), 0))
    with pytest.raises(ValueError, match='trained for 4 steps'):
        S.seed_state(os.path.join(out, 'seed_0'), S.seed_config(T.load_config(_cfg(tmp_path, steps=3)), 0))
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path, lr=1e-3),
                   '--seeds', '0']) == 2
    assert S.seed_state(str(tmp_path / 'empty'), S.seed_config(T.load_config(), 0)) == 'new'


@pytest.mark.slow  # a training process
def test_a_failed_seed_is_named_and_the_others_finish(tmp_path, data_dir):
    out = str(tmp_path / 'runs')
    # seed 1's folder holds a checkpoint that is not one: its process fails, seed 0 trains
    bad = os.path.join(out, 'seed_1', 'checkpoints')
    os.makedirs(bad)
    open(os.path.join(bad, 'last.pt'), 'w').write('not a checkpoint')
    yaml.safe_dump(S.seed_config(T.load_config(_cfg(tmp_path)), 1),
                   open(os.path.join(out, 'seed_1', 'config.yaml'), 'w'))
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--seeds', '0,1']) == 1
    summary = json.load(open(os.path.join(out, 'seeds.json')))
    assert [e['status'] for e in summary['seeds']] == ['trained', 'failed'] and summary['failed'] == [1]
    assert 'Traceback' in open(os.path.join(out, 'seed_1', 'train.log')).read()


def test_seeds_preloading_more_than_the_memory_are_refused(tmp_path, data_dir, monkeypatch, capsys):
    from badgr_learning import dataset as D
    need = D.image_bytes(D.dataset_files(data_dir))
    monkeypatch.setattr(D, 'memory_available', lambda: 2 * need)   # one copy fits, two do not
    out = str(tmp_path / 'runs')
    capsys.readouterr()
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--steps', '1',
                   '--seeds', '0,1', '--jobs', '2']) == 2
    err = capsys.readouterr().err
    assert 'x 2 processes' in err and 'set preload_images: false' in err, err
    assert not os.path.exists(os.path.join(out, 'seed_0', 'train.log'))   # no seed started
    # one at a time fits
    assert T.main(['--data', data_dir, '--out', out, '--config', _cfg(tmp_path), '--steps', '1',
                   '--seeds', '0', '--jobs', '1']) == 0
