"""The training dataset's camera: CameraInfo by hand, export from a bag's CameraInfo, generate's manifest
(run.camera), merge, the refusal of a dataset that mixes cameras, and model.json's `camera`."""

import dataclasses
import json
import math
import os

import h5py
import pytest
import yaml
from learning_fixtures import tiny_train_config, write_h5

from badgr_learning import camera as C
from badgr_learning import train as T
from badgr_learning.dataset_merge import merge_datasets
from badgr_learning.generate import manifest as generate_manifest
from badgr_learning.generate.plan import Plan, WorldRun
from badgr_learning.model import model_camera

HERE = os.path.dirname(os.path.abspath(__file__))
SHIPPED_JSON = os.path.join(HERE, '..', '..', '..', 'badgr_planner', 'models', 'default', 'model.json')


def test_camera_info_by_hand():
    # equidistant r = f theta: the width spans w / f rad; f = 64 / (85 deg in rad) -> 170 deg across 128 px
    f = 64.0 / math.radians(85.0)
    assert C.from_camera_info('equidistant', 128, f) == {'model': 'fisheye', 'fov_deg': 170.0}
    # pinhole: 2 atan(w / 2f); f = 64 px over 128 px -> 2 atan(1) = 90 deg
    assert C.from_camera_info('plumb_bob', 128, 64.0) == {'model': 'pinhole', 'fov_deg': 90.0}
    assert C.from_camera_info('rational_polynomial', 128, 0.0) == {'model': 'pinhole'}
    assert C.from_camera_info('', 128, 64.0) is None           # no calibration: says nothing
    with pytest.raises(ValueError, match='camera model must be one of pinhole, fisheye'):
        C.camera('spherical')


def test_shipped_model_without_camera_is_pinhole():
    meta = json.load(open(SHIPPED_JSON))
    assert 'camera' not in meta
    assert model_camera(meta) == {'model': 'pinhole'}
    fish = {'model': 'fisheye', 'fov_deg': 170.0}
    assert model_camera({'camera': {'model': 'fisheye', 'fov_deg': 170}}) == fish


def _episodes(n=40):
    return [{'collision': [0] * (n - 1) + [1]}]


def _generated(out_dir, names, camera='fisheye', sim=None):
    """A dataset folder as generate writes it: files with their `generate` attribute and manifest.json
    through generate's own manifest writer (entries with `run`, generate's WorldRun)."""
    os.makedirs(out_dir, exist_ok=True)
    plan = Plan('plan.yaml', camera, [], sim or {}, {}, {})
    m = generate_manifest.load(out_dir)
    for name in names:
        run = WorldRun(name, 'urban', 1, 'lidar', 10.0, camera)
        path = write_h5(os.path.join(out_dir, name + '.h5'), _episodes())
        with h5py.File(path, 'a') as f:
            f.attrs['generate'] = json.dumps(run.spec(plan), sort_keys=True)
            f.attrs.update({'source_bag': name, 'source_sha256': run.digest(plan), 'settings_sha256': 'x',
                            'stats': '{}'})
        entry = {'file': name + '.h5', 'source_bag': name, 'source_sha256': run.digest(plan),
                 'settings_sha256': 'x', 'stats': {}, 'steps': 40, 'sha256': 'x',
                 'run': dataclasses.asdict(run)}
        m = generate_manifest.store(out_dir, m, entry, {'camera': camera})
    return out_dir


def test_generated_entries_carry_their_camera_and_field_of_view(tmp_path):
    d = _generated(str(tmp_path / 'fish'), ['urban_s1'])
    entry = json.load(open(os.path.join(d, 'manifest.json')))['files'][0]
    assert entry['run']['camera'] == 'fisheye'
    assert C.of_entry(entry, d) == {'model': 'fisheye', 'fov_deg': 170.0}     # badgr_sim's default
    assert C.of_entry(entry) == {'model': 'fisheye', 'fov_deg': 170.0}        # the same without the file
    d2 = _generated(str(tmp_path / 'fish120'), ['urban_s2'], sim={'camera_fisheye_fov_deg': 120.0})
    entry2 = json.load(open(os.path.join(d2, 'manifest.json')))['files'][0]
    assert C.of_entry(entry2, d2) == {'model': 'fisheye', 'fov_deg': 120.0}   # the plan's sim override
    # pinhole: 90 deg vertical at 4:3 -> 2 atan(tan 45 deg * 4/3) = 106.26 deg across the width
    d3 = _generated(str(tmp_path / 'pin'), ['urban_s3'], camera='pinhole')
    entry3 = json.load(open(os.path.join(d3, 'manifest.json')))['files'][0]
    assert C.of_entry(entry3, d3) == {'model': 'pinhole', 'fov_deg': 106.26}
    # an entry of neither kind (an export made before the camera was recorded) counts as pinhole
    assert C.of_entry({'file': 'old.h5'}) == {'model': 'pinhole'}


def test_a_manifest_rewritten_from_generated_files_keeps_their_camera(tmp_path):
    # the improve loop's training folder: links to generated files, manifest.json written from the files
    # (export.write_manifest); without the run's camera every file read as pinhole and a fisheye fine-tune
    # was refused as "fine-tuning across cameras"
    from badgr_learning.export import write_manifest
    src = _generated(str(tmp_path / 'fish'), ['offroad_dense_s9', 'urban_s1'])
    d = tmp_path / 'train_data'
    d.mkdir()
    for name in ('offroad_dense_s9.h5', 'urban_s1.h5'):
        os.symlink(os.path.join(src, name), str(d / name))
    m = write_manifest(str(d))
    assert [e['run']['camera'] for e in m['files']] == ['fisheye', 'fisheye']
    files = [str(d / e['file']) for e in m['files']]
    assert C.dataset_camera(str(d), files) == {'model': 'fisheye', 'fov_deg': 170.0}


def test_fisheye_dataset_trains_a_fisheye_model(tmp_path):
    d = _generated(str(tmp_path / 'ds'), ['urban_s1', 'urban_s2'])
    cfg = tmp_path / 'cfg.yaml'
    cfg.write_text(yaml.safe_dump(tiny_train_config(steps=2, eval_every=1, checkpoint_every=1)))
    run = str(tmp_path / 'run')
    assert T.main(['--data', d, '--out', run, '--config', str(cfg)]) == 0
    meta = json.load(open(os.path.join(run, 'model.json')))
    assert meta['camera'] == {'model': 'fisheye', 'fov_deg': 170.0}
    assert meta['version'] == 1           # an added key: the readers take a model.json without it as pinhole


def test_a_dataset_mixing_cameras_is_refused_in_one_line(tmp_path, capsys):
    fish = _generated(str(tmp_path / 'fish'), ['urban_s1', 'urban_s2'])
    old = str(tmp_path / 'old')         # an older dataset: no camera anywhere -> pinhole
    os.makedirs(old)
    write_h5(os.path.join(old, 'offroad_s1.h5'), _episodes())
    json.dump({'format': 'badgr-dataset-manifest', 'version': 1, 'total_steps': 40,
               'files': [{'file': 'offroad_s1.h5', 'source_bag': 'offroad_s1', 'steps': 40}]},
              open(os.path.join(old, 'manifest.json'), 'w'))
    merged = str(tmp_path / 'merged')
    m = merge_datasets([fish, old], merged)
    # merge keeps each entry whole: the generated ones keep their run (camera), the old one has none
    by_file = {e['file']: e for e in m['files']}
    assert by_file['urban_s1.h5']['run']['camera'] == 'fisheye' and 'run' not in by_file['offroad_s1.h5']
    assert C.dataset_camera(fish, [os.path.join(fish, 'urban_s1.h5')]) == {'model': 'fisheye',
                                                                           'fov_deg': 170.0}
    cfg = tmp_path / 'cfg.yaml'
    cfg.write_text(yaml.safe_dump(tiny_train_config(steps=1)))
    run = str(tmp_path / 'run')
    capsys.readouterr()
    assert T.main(['--data', merged, '--out', run, '--config', str(cfg)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert ('mixes cameras: pinhole (1 file, e.g. offroad_s1.h5), fisheye 170 deg (2 files, e.g. '
            'urban_s1.h5)') in err
    assert not os.path.exists(os.path.join(run, 'model.json'))
    # --seeds refuses it once, before any seed starts
    assert T.main(['--data', merged, '--out', run, '--config', str(cfg), '--seeds', '0,1']) == 2
    assert 'mixes cameras' in capsys.readouterr().err
    assert not os.path.exists(os.path.join(run, 'seed_0'))
    # fields of view of one model count as one camera within a degree only
    assert C.same({'model': 'fisheye', 'fov_deg': 170.0}, {'model': 'fisheye', 'fov_deg': 170.6})
    assert not C.same({'model': 'fisheye', 'fov_deg': 170.0}, {'model': 'fisheye', 'fov_deg': 120.0})
    assert C.same({'model': 'pinhole'}, {'model': 'pinhole', 'fov_deg': 90.0})


def test_fine_tuning_across_cameras_is_refused(tmp_path, capsys):
    pin = _generated(str(tmp_path / 'pin'), ['urban_s1', 'urban_s2'], camera='pinhole')
    fish = _generated(str(tmp_path / 'fish'), ['urban_s3', 'urban_s4'])
    cfg = tmp_path / 'cfg.yaml'
    cfg.write_text(yaml.safe_dump(tiny_train_config(steps=2, eval_every=1, checkpoint_every=1)))
    run = str(tmp_path / 'run_pin')
    assert T.main(['--data', pin, '--out', run, '--config', str(cfg)]) == 0
    assert T.init_camera(run) == {'model': 'pinhole', 'fov_deg': 106.26}
    assert T.init_camera(os.path.join(run, 'checkpoints', 'last.pt')) == T.init_camera(run)
    assert T.init_camera(str(tmp_path)) is None            # no model.json: nothing to check against
    capsys.readouterr()
    for init in (run, os.path.join(run, 'model.pt'), os.path.join(run, 'checkpoints', 'last.pt')):
        out = str(tmp_path / 'ft')
        assert T.main(['--data', fish, '--out', out, '--config', str(cfg), '--init', init]) == 2
        err = capsys.readouterr().err
        assert 'trained on the pinhole 106.26 deg camera, the dataset is fisheye 170 deg' in err, err
        assert not os.path.exists(os.path.join(out, 'model.json'))
        assert T.main(['--data', fish, '--out', out, '--config', str(cfg), '--init', init,
                       '--seeds', '0,1']) == 2
        assert 'trained on the pinhole' in capsys.readouterr().err
        assert not os.path.exists(os.path.join(out, 'seed_0'))
    # the same camera fine-tunes
    pin2 = _generated(str(tmp_path / 'pin2'), ['urban_s5', 'urban_s6'], camera='pinhole')
    out = str(tmp_path / 'ft_pin')
    assert T.main(['--data', pin2, '--out', out, '--config', str(cfg), '--init', run]) == 0
    assert json.load(open(os.path.join(out, 'model.json')))['camera']['model'] == 'pinhole'


def _append_camera_info(bag_path, distortion_model, fx, width=160, height=120):
    import genpy
    import rosbag
    from sensor_msgs.msg import CameraInfo
    with rosbag.Bag(bag_path, 'r') as b:
        t0 = b.get_start_time()
    with rosbag.Bag(bag_path, 'a') as b:
        for i in range(3):
            m = CameraInfo(width=width, height=height, distortion_model=distortion_model)
            m.K = [fx, 0, width / 2, 0, fx, height / 2, 0, 0, 1]
            m.header.stamp = genpy.Time.from_sec(t0 + 0.1 * i)
            b.write('/camera/camera_info', m, m.header.stamp)


def test_export_reads_the_bags_camera_info(tmp_path, msgs):
    from badgr_learning.export import export
    from badgr_learning.synthetic import write_synthetic_bag
    bags = tmp_path / 'bags'
    bags.mkdir()
    for name in ('fish', 'plain'):
        write_synthetic_bag(str(bags / (name + '.bag')), duration_s=4.0)
    # 160 px wide, f = 80 / (85 deg in rad): 170 deg
    _append_camera_info(str(bags / 'fish.bag'), 'equidistant', 80.0 / math.radians(85.0))
    out = str(tmp_path / 'ds')
    res = export([str(bags)], out, jobs=1, progress=False)
    assert not res['failed']
    entries = {e['file']: e for e in res['manifest']['files']}
    assert entries['fish.h5']['camera'] == {'model': 'fisheye', 'fov_deg': 170.0}
    assert 'camera' not in entries['plain.h5']       # no CameraInfo: nothing recorded, counts as pinhole
    with h5py.File(os.path.join(out, 'fish.h5'), 'r') as f:
        assert json.loads(f.attrs['camera']) == {'model': 'fisheye', 'fov_deg': 170.0}
    with pytest.raises(ValueError, match=r'fisheye 170 deg \(1 file, e.g. fish.h5\), pinhole \(1 file'):
        C.dataset_camera(out, [os.path.join(out, 'fish.h5'), os.path.join(out, 'plain.h5')])
