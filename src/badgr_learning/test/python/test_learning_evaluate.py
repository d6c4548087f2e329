"""`evaluate`: every model on every data set, with training's holdout metrics."""
import json

import torch

from badgr_learning import evaluate as E
from badgr_learning import train as T
from badgr_learning.dataset import WindowDataset
from badgr_learning.model import BadgrModel
from learning_fixtures import write_h5


def test_models_times_sets_match_train_evaluate(tmp_path, capsys):
    d = tmp_path / 'ds'
    d.mkdir()
    write_h5(str(d / 'a.h5'), [{'collision': [0, 0, 0, 1]}, {'collision': [0, 0, 0, 0, 0]}])
    write_h5(str(d / 'b.h5'), [{'collision': [0, 1]}], image_fill=lambda i: 200)
    paths = {}
    for seed in (1, 2):
        torch.manual_seed(seed)
        p = tmp_path / ('m%d' % seed)
        p.mkdir()
        torch.save(BadgrModel.from_config(T.load_config()).state_dict(), str(p / 'model_state.pt'))
        paths['m%d' % seed] = str(p)                                # a run directory, as train --init takes
    out = tmp_path / 'r.json'
    rc = E.main(['--model', 'm1=%s' % paths['m1'], '--model', 'm2=%s/model_state.pt' % paths['m2'],
                 '--data', 'all=%s' % d, '--data', 'b=%s' % (d / 'b.h5'), '--json', str(out)])
    assert rc == 0
    res = json.load(open(str(out)))
    assert sorted(res) == ['all/m1', 'all/m2', 'b/m1', 'b/m2']
    assert res['all/m1']['windows'] == 11 and res['b/m2']['windows'] == 2     # every step starts a window
    # the same numbers as train.evaluate on the same files and weights
    cfg = T.load_config()
    net = BadgrModel.from_config(cfg)
    T.load_init_weights(net, paths['m2'])
    ds = WindowDataset([str(d / 'b.h5')], horizon=cfg['horizon'], action_low=cfg['action_low'],
                       action_high=cfg['action_high'])
    ref = T.evaluate(net, ds, cfg, torch.device('cpu'))
    assert res['b/m2']['loss'] == ref['loss']
    assert res['b/m2']['position_error_m'] == ref['position']['mean_error_m']
    assert '| b | m2 |' in capsys.readouterr().out


def test_bad_arguments_are_one_line(tmp_path, capsys):
    assert E.main(['--model', 'nameless', '--data', 'x=%s' % tmp_path]) == 2
    assert "expected NAME=VALUE" in capsys.readouterr().err
    assert E.main(['--model', 'm=%s' % tmp_path, '--data', 'x=%s' % tmp_path]) == 2
    assert 'no dataset files' in capsys.readouterr().err
