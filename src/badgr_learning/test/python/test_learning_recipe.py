"""recipe: the schema's refusals, and a recipe from bags to the TorchScript model, resumed stage by stage."""

import json
import os

import pytest
import torch
import yaml
from learning_fixtures import tiny_train_config

from badgr_learning import recipe as R
from badgr_learning import recipe_config as RC


def _write(tmp_path, doc, name='recipe.yaml'):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return str(p)


@pytest.mark.parametrize('stages, needle', [
    ([{'name': 'd', 'kind': 'collect', 'path': 'x'}], "kind 'collect': one of generate"),
    ([{'name': 'd', 'kind': 'dataset'}], 'stage d: missing key path'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x', 'plan': 'p'}], 'stage d: unknown key plan'),
    ([{'name': 'D', 'kind': 'dataset', 'path': 'x'}], 'stage D: name: letters a-z'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'}, {'name': 'd', 'kind': 'dataset', 'path': 'y'}],
     'stage d: name: a second stage'),
    ([{'name': 't', 'kind': 'train', 'data': 'd'}, {'name': 'd', 'kind': 'dataset', 'path': 'x'}],
     'stage t: data d: not an earlier stage of kind generate or dataset or export'),
    ([{'name': 'b', 'kind': 'bags', 'path': 'x'}, {'name': 't', 'kind': 'train', 'data': 'b'}],
     'stage t: data b: not an earlier stage'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'}, {'name': 't', 'kind': 'train', 'data': 'd',
                                                      'seeds': [0, 0]}], 'stage t: seeds: distinct'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'}, {'name': 't', 'kind': 'train', 'data': 'd'},
      {'name': 'm', 'kind': 'model', 'train': 't', 'seed': 3}], "seed 3: not one of stage t's seeds"),
    ([{'name': 'g', 'kind': 'generate', 'plan': 'p', 'jobs': 0}], 'stage g: jobs: an integer >= 1'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'}, {'name': 't', 'kind': 'train', 'data': 'd'},
      {'name': 'e', 'kind': 'ensemble', 'train': 't'}], 'stage e: train t: an ensemble needs .* two or more'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'},
      {'name': 't', 'kind': 'train', 'data': 'd', 'seeds': [0, 1]},
      {'name': 'e', 'kind': 'ensemble', 'train': 't', 'caution': -1}], 'stage e: caution: a number >= 0'),
    ([{'name': 'd', 'kind': 'dataset', 'path': 'x'}, {'name': 'e', 'kind': 'ensemble', 'train': 'd'}],
     'stage e: train d: not an earlier stage of kind train'),
])
def test_bad_recipes_are_refused_naming_the_stage_and_key(tmp_path, stages, needle):
    with pytest.raises(RC.RecipeError, match=needle.replace('(', r'\(')):
        RC.load(_write(tmp_path, {'name': 'x', 'stages': stages}))
    assert R.main([_write(tmp_path, {'name': 'x', 'stages': stages}), '--out', str(tmp_path / 'o')]) == 2


def test_paths_are_relative_to_the_recipe_or_found_by_package(tmp_path):
    base = str(tmp_path / 'recipes')
    assert RC.resolve('plans/p.yaml', base) == os.path.join(base, 'plans', 'p.yaml')
    assert RC.resolve('/abs/p.yaml', base) == '/abs/p.yaml'
    pytest.importorskip('rospkg')
    try:
        here = RC.resolve('$(find badgr_learning)/config/train.yaml', base)
    except RC.RecipeError:
        pytest.skip('badgr_learning is not on ROS_PACKAGE_PATH (workspace not sourced)')
    assert os.path.isfile(here)
    with pytest.raises(RC.RecipeError, match='no_such_pkg'):
        RC.resolve('$(find no_such_pkg)/x.yaml', base)


def _recipe(tmp_path, bags, finetune_steps=2):
    train_cfg = tmp_path / 'tiny.yaml'
    train_cfg.write_text(yaml.safe_dump(tiny_train_config()))
    return _write(tmp_path, {'name': 'tiny', 'stages': [
        {'name': 'bags', 'kind': 'bags', 'path': bags},
        {'name': 'data', 'kind': 'export', 'bags': 'bags', 'settings': {'bumpy_threshold_radps': 0.12}},
        {'name': 'base', 'kind': 'train', 'data': 'data', 'config': ['tiny.yaml'], 'seeds': [0, 1]},
        {'name': 'tuned', 'kind': 'train', 'data': 'data', 'config': ['tiny.yaml'], 'init': 'base',
         'overrides': {'steps': finetune_steps, 'horizon': 6}},
        {'name': 'model', 'kind': 'model', 'train': 'tuned'},
        {'name': 'ens', 'kind': 'ensemble', 'train': 'base', 'caution': 1.5}]})


@pytest.mark.slow  # trains four times (about a minute)
def test_a_recipe_from_bags_to_the_model_resumes_stage_by_stage(tmp_path, synthetic_bags):
    out = str(tmp_path / 'out')
    logs = []
    recipe = RC.load(_recipe(tmp_path, synthetic_bags))
    summary = R.Recipe(recipe, out, jobs=2, log=logs.append).run()
    assert [s['this_run'] for s in summary['stages']] == ['ran'] * 6
    # every stage's manifest: its inputs (with their sha256) and its outputs' sha256
    data = json.load(open(os.path.join(out, 'data.stage.json')))
    assert data['status'] == 'done' and data['inputs']['settings']['bumpy_threshold_radps'] == 0.12
    assert [os.path.basename(b['path']) for b in data['inputs']['bags']] == ['bag0.bag', 'bag1.bag']
    assert len(data['outputs']['files']) == 2
    assert all(len(f['sha256']) == 64 for f in data['outputs']['files'])
    base = json.load(open(os.path.join(out, 'base.stage.json')))
    assert sorted(base['outputs']['seeds']) == ['0', '1']
    tuned = json.load(open(os.path.join(out, 'tuned.stage.json')))
    # the fine-tune starts from base's first seed's weights, at its own H 6
    assert tuned['inputs']['init'] == base['outputs']['seeds']['0']['model_state']
    assert tuned['inputs']['config']['horizon'] == 6 and tuned['inputs']['config']['steps'] == 2
    # the model stage's TorchScript file runs on the contract's shapes: 1 image, 5 sequences of H 6
    model = summary['model']
    meta = json.load(open(model['model_json']['path']))
    assert meta['horizon'] == 6 and model['traced_vs_eager_max_abs'] <= 1e-5
    net = torch.jit.load(model['model_pt']['path'])
    img = torch.zeros(1, meta['image_height'], meta['image_width'], 3, dtype=torch.uint8)
    coll, bumpy, pos = net(img, torch.full((5, 6, 2), 1.0))
    assert tuple(coll.shape) == (5, 6) and tuple(pos.shape) == (5, 6, 2)
    assert json.load(open(os.path.join(out, 'recipe.json')))['model'] == model
    # the ensemble stage: base's two seeds as one model.pt, the mean and the caution of their collision heads
    ens = summary['ensembles']['ens']
    ens_meta = json.load(open(ens['model_json']['path']))
    assert ens_meta['ensemble'] == 2 and ens_meta['caution'] == 1.5
    assert ens['traced_vs_members_max_abs'] <= 1e-5
    assert [m['model_sha256'] for m in ens_meta['members']] == [
        base['outputs']['seeds'][k]['model']['sha256'] for k in ('0', '1')]
    members = [torch.jit.load(base['outputs']['seeds'][k]['model']['path']) for k in ('0', '1')]
    img0 = torch.zeros(1, ens_meta['image_height'], ens_meta['image_width'], 3, dtype=torch.uint8)
    acts = torch.full((3, ens_meta['horizon'], 2), 0.5)
    c = torch.stack([m(img0, acts)[0] for m in members])
    want = (c.mean(0) + 1.5 * c.std(0)).clamp(0.0, 1.0)
    assert torch.allclose(torch.jit.load(ens['model_pt']['path'])(img0, acts)[0], want, atol=1e-5)

    # a rerun does nothing: every stage done with the same inputs and intact outputs
    logs.clear()
    summary = R.Recipe(RC.load(_recipe(tmp_path, synthetic_bags)), out, log=logs.append).run()
    assert [s['this_run'] for s in summary['stages']] == ['skipped'] * 6
    assert sum('skipped' in m for m in logs) == 6

    # a changed fine-tune: bags, export and base are kept, tuned and model run again
    summary = R.Recipe(RC.load(_recipe(tmp_path, synthetic_bags, finetune_steps=3)), out,
                       log=logs.append).run()
    assert [s['this_run'] for s in summary['stages']] == ['skipped'] * 3 + ['ran'] * 2 + ['skipped']
    assert json.load(open(os.path.join(out, 'tuned', 'seed_0', 'metrics.json')))['step'] == 3

    # a damaged output is noticed: the model stage runs again
    with open(summary['model']['model_pt']['path'], 'ab') as f:
        f.write(b'x')
    logs.clear()
    summary = R.Recipe(RC.load(_recipe(tmp_path, synthetic_bags, finetune_steps=3)), out,
                       log=logs.append).run()
    assert [s['this_run'] for s in summary['stages']] == ['skipped'] * 4 + ['ran', 'skipped']
    assert any('changed (sha256)' in m for m in logs)
    assert R.main([_recipe(tmp_path, synthetic_bags, finetune_steps=3), '--out', out, '--check']) == 0
    assert [s[2] for s in R.stage_states(recipe, out)] == ['done'] * 6
    other = RC.load(_write(tmp_path, {'name': 'o', 'stages': [
        {'name': 'data', 'kind': 'dataset', 'path': 'x'}, {'name': 'new', 'kind': 'dataset', 'path': 'y'}]},
        name='other.yaml'))
    assert [s[2] for s in R.stage_states(other, out)] == ['holds the export stage of another recipe',
                                                          'not started']


@pytest.mark.slow  # trains three times
def test_an_interrupted_stage_resumes(tmp_path, synthetic_bags, monkeypatch):
    out = str(tmp_path / 'out')

    def interrupted(run, out_dir):
        raise KeyboardInterrupt
    monkeypatch.setattr(R, 'export_model', interrupted)
    with pytest.raises(KeyboardInterrupt):
        R.Recipe(RC.load(_recipe(tmp_path, synthetic_bags)), out, log=lambda m: None).run()
    assert json.load(open(os.path.join(out, 'model.stage.json')))['status'] == 'running'
    monkeypatch.undo()
    logs = []
    summary = R.Recipe(RC.load(_recipe(tmp_path, synthetic_bags)), out, log=logs.append).run()
    assert [s['this_run'] for s in summary['stages']] == ['skipped'] * 4 + ['ran', 'ran']  # ens: not reached
    assert any('model (model): was interrupted' in m for m in logs)


def test_merge_joins_datasets_and_refuses_a_name_twice(tmp_path, synthetic_bags):
    from badgr_learning.dataset import dataset_files
    from badgr_learning.dataset_merge import merge_datasets
    from badgr_learning.export import export
    a, b = str(tmp_path / 'a'), str(tmp_path / 'b')
    ma = export([os.path.join(synthetic_bags, 'bag0.bag')], a, jobs=1, progress=False)['manifest']
    mb = export([os.path.join(synthetic_bags, 'bag1.bag')], b, jobs=1, progress=False)['manifest']
    # as a recipe: two dataset stages and their merge (no training)
    out = str(tmp_path / 'out')
    recipe = RC.load(_write(tmp_path, {'name': 'm', 'stages': [
        {'name': 'a', 'kind': 'dataset', 'path': a}, {'name': 'b', 'kind': 'dataset', 'path': b},
        {'name': 'ab', 'kind': 'merge', 'data': ['a', 'b']}]}))
    R.Recipe(recipe, out, log=lambda m: None).run()
    merged = os.path.join(out, 'ab')
    assert [os.path.basename(f) for f in dataset_files(merged)] == ['bag0.h5', 'bag1.h5']
    assert os.path.samefile(os.path.join(merged, 'bag0.h5'), os.path.join(a, 'bag0.h5'))  # linked
    m = json.load(open(os.path.join(merged, 'manifest.json')))
    assert m['total_steps'] == ma['total_steps'] + mb['total_steps']
    assert [f['file'] for f in m['files']] == ['bag0.h5', 'bag1.h5'] and len(m['merged_from']) == 2
    with pytest.raises(ValueError, match='bag0.h5 is in both'):
        merge_datasets([a, a], str(tmp_path / 'twice'))
    with pytest.raises(RC.RecipeError, match='data: two or more distinct'):
        RC.load(_write(tmp_path, {'name': 'm', 'stages': [
            {'name': 'a', 'kind': 'dataset', 'path': a}, {'name': 'ab', 'kind': 'merge', 'data': ['a']}]}))


def test_a_generate_stage_depends_on_its_detectors_thresholds(tmp_path, monkeypatch):
    """A generate stage's inputs hold the thresholds of the detectors its plan uses (imu: the IMU collision
    detector and the bumpiness labeller), so a threshold changed in detectors.yaml restarts the stage."""
    from badgr_learning.generate import detectors as D
    plan = tmp_path / 'plan.yaml'
    plan.write_text(yaml.safe_dump({'duration_s': 10, 'worlds': [
        {'world': 'offroad', 'seeds': [1], 'detector': 'imu'}]}))
    st = {'name': 'g', 'kind': 'generate', 'plan': str(plan)}
    inputs = R.Recipe._inputs_generate(None, st)
    assert inputs['detectors'] == D.detector_thresholds('imu')
    assert set(inputs['detectors']) == {'imu_collision_detector', 'bumpiness_labeller'}
    real = D.detector_thresholds

    def quiet_off(detector, config=None):
        out = real(detector, config)
        out['imu_collision_detector']['quiet_gyro_radps'] = 0.0
        return out
    monkeypatch.setattr(D, 'detector_thresholds', quiet_off)
    assert R.Recipe._inputs_generate(None, st) != inputs


def test_a_generate_stage_keeps_its_files_when_only_thresholds_changed(tmp_path):
    """Inputs changed: a stage starts from an empty folder, except a generate stage with the recorded plan
    (only the thresholds differ: generate regenerates what they label differently and keeps the rest)."""
    rec = R.Recipe({'name': 'r', 'stages': []}, str(tmp_path))
    plan = {'duration_s': 10, 'worlds': [{'world': 'offroad', 'seeds': [1], 'detector': 'imu'}]}
    st = {'name': 'g', 'kind': 'generate', 'plan': 'p.yaml'}
    new = {'plan_content': plan, 'detectors': {'imu_collision_detector': {'quiet_gyro_radps': 0.06}}}
    assert rec._wipe_on_change(st, new)                                  # nothing recorded
    (tmp_path / 'g.stage.json').write_text(json.dumps({'inputs': {'plan_content': plan}}))
    assert not rec._wipe_on_change(st, new)                              # same plan: keep the files
    other = dict(plan, duration_s=20)
    (tmp_path / 'g.stage.json').write_text(json.dumps({'inputs': {'plan_content': other}}))
    assert rec._wipe_on_change(st, new)                                  # another plan: start empty
    assert rec._wipe_on_change({'name': 'g', 'kind': 'merge'}, new)      # other kinds: always
