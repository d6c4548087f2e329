"""The shipped model's recipes (badgr_planner/models/default/recipe.yaml, recipe_smoke.yaml): the full one
is consistent with its plans and training configs; the smoke one runs from nothing to a model of the
shipped model's kind."""

import json
import os

import pytest

from badgr_learning import recipe as R
from badgr_learning import recipe_config as RC
from badgr_learning.dataset import holdout_patterns, is_holdout
from badgr_learning.train import load_config

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL_DIR = os.path.join(HERE, '..', '..', '..', 'badgr_planner', 'models', 'default')


def _recipe(name):
    try:
        return RC.load(os.path.join(MODEL_DIR, name))
    except RC.RecipeError as e:
        if 'ROS_PACKAGE_PATH' in str(e):
            pytest.skip('the workspace is not sourced: %s' % e)
        raise


def test_the_full_recipe_matches_the_shipped_model():
    from badgr_learning.generate.plan import load_plan
    recipe = _recipe('recipe.yaml')
    stages = {s['name']: s for s in recipe['stages']}
    runs = [r for s in recipe['stages'] if s['kind'] == 'generate' for r in load_plan(s['plan']).runs]
    # 40 urban + 6 offroad + 20 offroad_dense + 18 offroad_thick worlds = 84, 300 s each: 7.0 h of sim time
    assert len(runs) == 84 and len({r.name for r in runs}) == 84
    assert sum(r.duration_s for r in runs) == 84 * 300
    assert {r.camera for r in runs} == {'pinhole'}
    assert {(r.world, r.detector) for r in runs} == {('urban', 'lidar'), ('offroad', 'imu'),
                                                     ('offroad_dense', 'imu'), ('offroad_thick', 'imu')}
    shipped = json.load(open(os.path.join(MODEL_DIR, 'model.json')))
    cfgs = {k: load_config(stages[k]['config'], stages[k].get('overrides'))
            for k in ('base', 'h12', 'mirror')}
    # the held-out worlds are generated files' names, two whole worlds
    names = [r.name for r in runs]
    for cfg in cfgs.values():
        assert sorted(n for n in names if is_holdout(n, holdout_patterns(cfg['holdout_bags']))) == \
            ['offroad_s6', 'urban_s6']
    # the last stage's config is the shipped one's except its step count and holdout names;
    # 20000 + 5000 + 10000 steps = the shipped chain's 12000 + 8000 + 5000 + 5000 + 5000
    last = dict(cfgs['mirror'])
    for k in ('steps', 'holdout_bags'):
        last.pop(k)
        shipped['config'].pop(k)
    # options the trainer gained after the shipped model was trained: at the default that is the old
    # behaviour (balance_bumpy false: the collision sampler alone)
    newer = {'balance_bumpy': False}
    for k, v in newer.items():
        assert k not in shipped['config'] and last.pop(k) == v
    assert last == shipped['config']
    assert sum(c['steps'] for c in cfgs.values()) == 12000 + 8000 + 5000 + 5000 + 5000
    assert (cfgs['base']['horizon'], cfgs['h12']['horizon'], cfgs['base']['keep_best']) == (8, 12, True)
    assert stages['h12']['init'] == 'base' and stages['mirror']['init'] == 'h12'
    assert stages['model']['train'] == 'mirror'


@pytest.mark.slow  # generates 2 worlds x 60 s and trains 3 times: about 2 minutes on 2 cores
def test_the_smoke_recipe_makes_a_model_from_nothing(tmp_path):
    pytest.importorskip('mujoco')
    recipe = _recipe('recipe_smoke.yaml')
    out = str(tmp_path / 'smoke')
    summary = R.Recipe(recipe, out, log=lambda m: None).run()
    assert [s['this_run'] for s in summary['stages']] == ['ran'] * 5
    data = json.load(open(os.path.join(out, 'data.stage.json')))
    assert [os.path.basename(f['path']) for f in data['outputs']['files']] == ['offroad_s1.h5', 'urban_s1.h5']
    meta = json.load(open(summary['model']['model_json']['path']))
    shipped = json.load(open(os.path.join(MODEL_DIR, 'model.json')))
    for k in ('horizon', 'dt', 'image_height', 'image_width', 'action_low', 'action_high', 'outputs'):
        assert meta[k] == shipped[k], k
    assert meta['config']['mirror_prob'] == 0.5 and meta['config']['steps'] == 10
    assert meta['dataset_manifest_sha256'] == data['outputs']['manifest']['sha256']
    # done: a rerun skips every stage
    summary = R.Recipe(_recipe('recipe_smoke.yaml'), out, log=lambda m: None).run()
    assert [s['this_run'] for s in summary['stages']] == ['skipped'] * 5
