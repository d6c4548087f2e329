"""`generate` (badgr_learning.generate): the plan, and short runs of one world and seed in-process.

The file-level tests (loader, schema, identical bytes, --verify, resume, disk check) drive the runs with a
scripted detector double (`ScriptedDetectors`: a LIDAR-like rule and a 20 Hz bumpiness figure), so they
test the generator, not the detectors; `test_bound_cores_*` run the real detectors (badgr_drivers.cores)
when the binding is built.
"""
import json
import os
import shutil

import h5py
import numpy as np
import pytest

from badgr_learning import schema
from badgr_learning.generate import detectors as D
from badgr_learning.generate import manifest as M
from badgr_learning.generate import runner
from badgr_learning.generate.cli import main as generate_main
from badgr_learning.generate.plan import PlanError, parse_plan, parse_shard, shard_runs

pytest.importorskip('mujoco')

DURATION_S = 12.0


class ScriptedDetectors:
    """Test double of generate.detectors.RunDetectors: a collision (kind CLOSE) when a LIDAR return is
    within 0.35 m of the laser, one message per scan; bumpiness = |(wx, wy)| of the IMU at 20 Hz, bumpy
    above 0.1 rad/s."""

    def __init__(self, detector, profile, on_collision, on_bumpiness, config=None):
        self.on_collision, self.on_bumpiness = on_collision, on_bumpiness
        self.next_bump_t = 0.0

    def set_scan_geometry(self, *geometry):
        pass

    def imu_sample(self, t, accel, gyro):
        if t >= self.next_bump_t - 1e-9:
            self.next_bump_t = t + 0.05
            w = float(np.hypot(gyro[0], gyro[1]))
            self.on_bumpiness(t, w, w > 0.1)

    def command(self, t, linear_mps):
        pass

    def odometry(self, t, linear_mps):
        pass

    def scan(self, t, ranges):
        hit = bool(np.min(ranges) < 0.35)
        self.on_collision(t, hit, 1 if hit else 0)


def _plan(*entries, duration_s=DURATION_S):
    return parse_plan({'duration_s': duration_s, 'worlds': list(entries)}, 'test plan')


URBAN = {'world': 'urban', 'seeds': [1], 'detector': 'lidar'}
EMPTY = {'world': 'empty', 'seeds': [2], 'detector': 'lidar'}


@pytest.fixture
def scripted(monkeypatch):
    monkeypatch.setattr(D, 'RunDetectors', ScriptedDetectors)


@pytest.fixture(scope='module')
def generated(tmp_path_factory):
    """One urban run (seed 1, 12 s) generated twice into two folders, with the scripted detectors."""
    mp = pytest.MonkeyPatch()
    mp.setattr(D, 'RunDetectors', ScriptedDetectors)
    base = tmp_path_factory.mktemp('generate')
    out = []
    for k in range(2):
        d = str(base / ('ds%d' % k))
        res = runner.generate(_plan(URBAN), d, jobs=1, progress=False, log=lambda m: None)
        assert not res['failed'], res['failed']
        out.append(d)
    mp.undo()
    return out


# ---------------------------------------------------------------------------------------------- the plan
def test_plan_expands_worlds_times_seeds_in_order():
    plan = parse_plan({'duration_s': 60, 'camera': 'fisheye', 'worlds': [
        {'world': 'urban', 'seeds': '1-3', 'detector': 'lidar'},
        {'world': 'offroad', 'seeds': [5, 2], 'detector': 'imu', 'duration_s': 30}]})
    # urban 1, 2, 3 then offroad 2, 5 (seeds sorted): 3 + 2 = 5 runs
    assert [r.name for r in plan.runs] == ['urban_s1', 'urban_s2', 'urban_s3', 'offroad_s2', 'offroad_s5']
    assert [r.duration_s for r in plan.runs] == [60.0, 60.0, 60.0, 30.0, 30.0]
    assert {r.camera for r in plan.runs} == {'fisheye'}
    assert plan.runs[3].detector == 'imu'


@pytest.mark.parametrize('d, message', [
    ({'worlds': [{'world': 'moon', 'seeds': [1]}]}, "world must be one of"),
    ({'worlds': [{'world': 'urban', 'seeds': 'x'}]}, "seed 'x' is neither"),
    ({'worlds': [{'world': 'urban', 'seeds': [1], 'detector': 'radar'}]}, "detector must be one of"),
    ({'worlds': [URBAN, URBAN]}, "run urban_s1 is listed twice"),
    ({'worlds': [URBAN], 'duration_s': 0}, "duration_s must be a number > 0"),
    ({'worlds': [URBAN], 'camera': 'thermal'}, "camera must be one of"),
    ({'worlds': [URBAN], 'sim': {'lidar_beams': 0}}, "sim: lidar_beams 0 is outside"),
    ({'worlds': [URBAN], 'collector': {'backup_speed_mps': -1.0}}, "collector: "),
    ({'worlds': [URBAN], 'collector': {'seed': 3}}, "collector: seed is set per run"),
    ({'worlds': [URBAN], 'export': {'rate_hz': 0}}, "export: rate_hz must be > 0"),
    ({'worlds': [URBAN], 'wolds': []}, "unknown key wolds"),
])
def test_plan_errors_name_the_key(d, message):
    with pytest.raises(PlanError, match='test plan: .*' + message):
        parse_plan(d, 'test plan')


def test_shards_split_a_plan_without_overlap():
    plan = parse_plan({'worlds': [{'world': 'urban', 'seeds': '1-7'}]})
    parts = [shard_runs(plan.runs, parse_shard('%d/3' % k)) for k in range(3)]
    # 7 runs over 3 shards: indices 0,3,6 | 1,4 | 2,5
    assert [[r.seed for r in p] for p in parts] == [[1, 4, 7], [2, 5], [3, 6]]
    for bad in ('3/3', '1', '-1/2', 'a/b', '0/0'):
        with pytest.raises(PlanError, match='--shard must be K/N'):
            parse_shard(bad)


def test_committed_plans_parse():
    here = os.path.dirname(os.path.abspath(__file__))
    from badgr_learning.generate.plan import load_plan
    smoke = load_plan(os.path.join(here, '..', '..', 'config', 'generate_smoke.yaml'))
    paper = load_plan(os.path.join(here, '..', '..', 'config', 'generate_paper.yaml'))
    assert [r.name for r in smoke.runs] == ['urban_s1', 'offroad_s1']
    # 40 x 2160 s + 6 x 7200 s + 10 x 2160 s = 151200 s = 42 h, the paper's volume
    assert sum(r.duration_s for r in paper.runs) == 42 * 3600
    assert paper.camera == 'fisheye'


def test_original_form_keeps_its_digest_and_file_name():
    """A run of the original entry form ({world, seeds}) has the spec, digest and file name it had before
    the world_seed / world_file / seed / name forms (a long generation resumes across that change)."""
    plan = parse_plan({'duration_s': 2160, 'camera': 'fisheye', 'export': {'bumpy_threshold_radps': 0.12},
                       'worlds': [{'world': 'offroad_dense', 'seeds': [3, 250], 'detector': 'imu'}]}, 'pin')
    r = plan.runs[0]
    assert r.spec(plan)['run'] == {'name': 'offroad_dense_s3', 'world': 'offroad_dense', 'seed': 3,
                                   'detector': 'imu', 'duration_s': 2160.0, 'camera': 'fisheye'}
    assert M.file_name(r) == 'offroad_dense_s3.h5'
    assert r.digest(plan) == 'a33b5f808aacd2ab85591aadd86d1fe7d3b16021f5876c52dc8eee9bd23c834c'
    assert plan.runs[1].digest(plan) == '037ae1b8aabdf859c7c5494e12c56361913d66bd9a88a4ef476e1fe99fd6425b'
    from badgr_learning.fileio import sha256_json
    assert sha256_json(runner.plan_dict(plan)) == \
        '3fdbc6bd3f29f9d61ba4923326a6106b213127fd1049b8094dd1261f286cd4b2'


def _world_file(tmp_path, kind='empty', seed=2, name='mine.yaml'):
    from badgr_sim import world as W
    path = tmp_path / name
    W.save(W.generate(kind, seed), str(path))
    return path


def test_plan_runs_of_one_world_with_their_own_seeds(tmp_path):
    _world_file(tmp_path, 'offroad_dense', 9)
    plan = parse_plan({'duration_s': 60, 'worlds': [
        {'world': 'offroad_dense', 'world_seed': 9, 'seeds': '0-2', 'detector': 'imu'},
        {'world_file': 'mine.yaml', 'seeds': [0, 1]},
        {'name': 'r01_mine_c00', 'world_file': 'mine.yaml', 'seed': 2000, 'duration_s': 30}]},
        'test plan', str(tmp_path))
    assert [r.name for r in plan.runs] == ['offroad_dense_w9_s0', 'offroad_dense_w9_s1',
                                           'offroad_dense_w9_s2', 'mine_s0', 'mine_s1', 'r01_mine_c00']
    a, b = plan.runs[:2]
    assert (a.world_seed, a.seed, b.world_seed, b.seed) == (9, 0, 9, 1) and a.digest(plan) != b.digest(plan)
    f = plan.runs[5]
    assert f.world_file == str(tmp_path / 'mine.yaml') and f.world == 'mine' and f.seed == 2000
    assert f.duration_s == 30.0
    # the spec names the world file by its name and content, not by where it lies
    run = f.spec(plan)['run']
    assert run['world_file'] == 'mine.yaml' and len(run['world_sha256']) == 64 and 'world_seed' not in run
    moved = tmp_path / 'moved'
    moved.mkdir()
    shutil.copy(str(tmp_path / 'mine.yaml'), str(moved / 'mine.yaml'))
    again = parse_plan({'duration_s': 60, 'worlds': [
        {'name': 'r01_mine_c00', 'world_file': 'mine.yaml', 'seed': 2000, 'duration_s': 30}]},
        'test plan', str(moved))
    assert again.runs[0].digest(again) == f.digest(plan)


@pytest.mark.parametrize('entry, message', [
    ({'world': 'urban', 'world_file': 'mine.yaml', 'seeds': [1]}, "give world .* or world_file .*, not both"),
    ({'seeds': [1]}, "give world .* or world_file .*, not neither"),
    ({'world_file': 'nope.yaml', 'seeds': [1]}, "world_file .*nope.yaml: No such file"),
    ({'world_file': 'bad.yaml', 'seeds': [1]}, "world_file .*bad.yaml: not a world description: "),
    ({'world_file': 'mine.yaml', 'world_seed': 3, 'seeds': [1]}, "world_seed: a world YAML carries its own"),
    ({'world': 'urban', 'world_seed': -1, 'seeds': [1]}, "world_seed must be an integer >= 0"),
    ({'world': 'urban', 'seeds': [1], 'seed': 1}, "give seeds .* or seed .*, not both"),
    ({'world': 'urban'}, "give seeds .* or seed .*, not neither"),
    ({'world': 'urban', 'seed': 'x'}, "seed must be an integer >= 0"),
    ({'world': 'urban', 'name': 'a', 'seeds': [1, 2]}, "name names one run: give seed"),
    ({'world': 'urban', 'name': 'a/b', 'seed': 1}, "name: use letters, digits"),
])
def test_plan_entry_forms_errors_name_the_key(tmp_path, entry, message):
    _world_file(tmp_path)
    (tmp_path / 'bad.yaml').write_text('name: x\n')
    with pytest.raises(PlanError, match=r'test plan: worlds\[0\]: ' + message):
        parse_plan({'worlds': [entry]}, 'test plan', str(tmp_path))


def test_two_runs_named_alike_are_refused(tmp_path):
    with pytest.raises(PlanError, match=r'worlds\[1\]: run a is listed twice'):
        parse_plan({'worlds': [{'world': 'urban', 'name': 'a', 'seed': 1},
                               {'world': 'offroad', 'name': 'a', 'seed': 2}]}, 'test plan')


def _arrays(path):
    with h5py.File(path, 'r') as f:
        arrays = {k: f[k][:] for k in ('stamp', 'image', 'commands', 'position', 'collision')}
        return arrays, json.loads(f.attrs['generate'])


def test_a_world_file_or_world_seed_is_the_world_and_the_seed_only_the_walk(scripted, tmp_path):
    """empty seed 2 three ways: the original form, its world saved as a YAML driven with seed 2, the world
    type with world_seed 2 and seed 2: the same data. With seed 3 in the same world: another random walk."""
    _world_file(tmp_path)
    plan = parse_plan({'duration_s': 4.0, 'worlds': [
        EMPTY, {'world_file': 'mine.yaml', 'seed': 2}, {'world': 'empty', 'world_seed': 2, 'seeds': [2, 3]}]},
        'test plan', str(tmp_path))
    d = str(tmp_path / 'ds')
    res = runner.generate(plan, d, jobs=1, progress=False, log=lambda m: None)
    assert not res['failed'], res['failed']
    assert sorted(os.listdir(d)) == ['empty_s2.h5', 'empty_w2_s2.h5', 'empty_w2_s3.h5', 'manifest.json',
                                     'mine_s2.h5']
    ref, spec = _arrays(os.path.join(d, 'empty_s2.h5'))
    assert 'world_file' not in spec['run'] and 'world_seed' not in spec['run']
    for name in ('mine_s2.h5', 'empty_w2_s2.h5'):
        got, spec = _arrays(os.path.join(d, name))
        for k in ref:
            np.testing.assert_array_equal(got[k], ref[k], err_msg='%s %s' % (name, k))
    other, spec = _arrays(os.path.join(d, 'empty_w2_s3.h5'))
    assert spec['run']['world_seed'] == 2 and spec['run']['seed'] == 3
    assert other['position'].shape != ref['position'].shape or \
        not np.array_equal(other['position'], ref['position'])
    # the manifest entries carry the run as its spec says, file names distinct
    runs = {e['file']: e['run'] for e in res['manifest']['files']}
    assert runs['mine_s2.h5']['world_file'] == 'mine.yaml'


def test_a_world_file_changed_after_the_plan_was_read_fails_that_run(scripted, tmp_path):
    _world_file(tmp_path)
    plan = parse_plan({'duration_s': 2.0, 'worlds': [{'world_file': 'mine.yaml', 'seed': 1}]}, 'test plan',
                      str(tmp_path))
    _world_file(tmp_path, 'wall', 0)
    res = runner.generate(plan, str(tmp_path / 'ds'), jobs=1, progress=False, log=lambda m: None)
    assert len(res['failed']) == 1 and 'world file' in res['failed'][0]['error'] \
        and 'changed since the plan was read' in res['failed'][0]['error']


# ---------------------------------------------------------------------------------------------- the files
def test_dataset_is_read_by_the_trainers_loader(generated):
    from badgr_learning.dataset import WindowDataset, dataset_files
    files = dataset_files(generated[0])
    assert [os.path.basename(f) for f in files] == ['urban_s1.h5']
    ds = WindowDataset(files, 4, (0.75, -1.0), (1.25, 1.0))
    assert len(ds) > 0
    item = ds[0]
    assert tuple(item['image'].shape) == (96, 128, 3) and tuple(item['actions'].shape) == (4, 2)


def test_schema_equals_exports(generated, data_dir):
    """Same arrays (dtype, trailing shape), same attributes as a file export wrote (plus `generate`)."""
    exported = sorted(f for f in os.listdir(data_dir) if f.endswith('.h5'))[0]
    with h5py.File(os.path.join(data_dir, exported), 'r') as a, \
            h5py.File(os.path.join(generated[0], 'urban_s1.h5'), 'r') as b:
        assert sorted(a.keys()) == sorted(b.keys())
        for k in a.keys():
            assert (a[k].dtype, a[k].shape[1:]) == (b[k].dtype, b[k].shape[1:]), k
        assert sorted(set(b.attrs) - {'generate', 'detectors'}) == sorted(a.attrs)
        assert b.attrs['format'] == schema.FORMAT and b.attrs['dt'] == 0.25
        stats = json.loads(b.attrs['stats'])
        assert stats['steps'] == b['stamp'].shape[0] > 0
        # the 4 Hz grid: consecutive kept steps are 0.25 s apart within an episode
        st, ep = b['stamp'][:], b['episode'][:]
        same = ep[1:] == ep[:-1]
        np.testing.assert_allclose(np.diff(st)[same], 0.25, atol=1e-9)
        # every kept step's image is its own step's frame: image_stamp == stamp
        np.testing.assert_array_equal(b['image_stamp'][:], st)


def test_rerun_gives_identical_bytes_and_manifest(generated):
    a, b = (M.load(d)['files'][0] for d in generated)
    assert a['sha256'] == b['sha256'] and a['steps'] == b['steps'] > 0
    with open(os.path.join(generated[0], 'manifest.json')) as f1, \
            open(os.path.join(generated[1], 'manifest.json')) as f2:
        assert f1.read() == f2.read()


def test_verify_passes_then_fails_on_a_tampered_file(generated, scripted, tmp_path, capsys):
    d = str(tmp_path / 'ds')
    shutil.copytree(generated[0], d)
    plan_file = str(tmp_path / 'plan.yaml')
    with open(plan_file, 'w') as f:
        json.dump({'duration_s': DURATION_S, 'worlds': [URBAN]}, f)   # JSON is YAML
    assert generate_main([plan_file, '--out', d, '--verify']) == 0
    path = os.path.join(d, 'urban_s1.h5')
    with open(path, 'r+b') as f:       # flip one byte in the middle of the file
        f.seek(os.path.getsize(path) // 2)
        byte = f.read(1)
        f.seek(-1, 1)
        f.write(bytes([byte[0] ^ 0xFF]))
    capsys.readouterr()
    assert generate_main([plan_file, '--out', d, '--verify']) == 1
    assert 'MISMATCH: urban_s1.h5: sha256' in capsys.readouterr().err


def test_resume_skips_finished_worlds(generated, scripted, tmp_path):
    d = str(tmp_path / 'ds')
    shutil.copytree(generated[0], d)
    before = os.stat(os.path.join(d, 'urban_s1.h5')).st_mtime_ns
    res = runner.generate(_plan(URBAN, EMPTY), d, jobs=1, progress=False, log=lambda m: None)
    # urban_s1 is finished (entry + file with its sha256): only empty_s2 runs
    assert [r.name for r in res['skipped']] == ['urban_s1']
    assert [g['run'] for g in res['generated']] == ['empty_s2']
    assert os.stat(os.path.join(d, 'urban_s1.h5')).st_mtime_ns == before
    assert [e['file'] for e in res['manifest']['files']] == ['empty_s2.h5', 'urban_s1.h5']
    assert res['manifest']['total_steps'] == sum(e['steps'] for e in res['manifest']['files'])
    # a changed plan entry (another duration) is not the finished run: regenerated
    res = runner.generate(_plan(URBAN, duration_s=DURATION_S / 2), d, jobs=1, progress=False,
                          log=lambda m: None)
    assert [g['run'] for g in res['generated']] == ['urban_s1']


def test_resume_regenerates_a_file_labelled_with_other_thresholds(generated):
    """A finished file whose entry records other detector thresholds than badgr_drivers' detectors.yaml
    has now (the quiet rule switched on, say) is not done; one that records none is kept."""
    plan = _plan(URBAN)
    run = plan.runs[0]
    man = M.load(generated[0], None)
    now = D.detector_thresholds(run.detector)
    assert M.entries(man)['urban_s1.h5']['detectors'] == now
    assert M.done(man, run, plan, generated[0], now)
    other = {k: dict(v) for k, v in now.items()}
    other['bumpiness_labeller']['threshold_radps'] = 0.2
    assert not M.done(man, run, plan, generated[0], other)
    legacy = {'files': [{k: v for k, v in M.entries(man)['urban_s1.h5'].items() if k != 'detectors'}]}
    assert M.done(legacy, run, plan, generated[0], other)


def test_disk_space_is_checked_before_each_world(scripted, tmp_path, monkeypatch):
    import collections
    usage = collections.namedtuple('usage', 'total used free')
    monkeypatch.setattr(runner.shutil, 'disk_usage', lambda p: usage(10 ** 9, 10 ** 9 - 10 ** 6, 10 ** 6))
    res = runner.generate(_plan(URBAN), str(tmp_path / 'ds'), jobs=1, progress=False, log=lambda m: None)
    # 12 s at 4 Hz: 49 steps x 96 x 128 x 3 B = 1.8 MB, plus the 64 MiB margin: 68.9 MB > 1 MB free
    assert len(res['failed']) == 1
    assert 'not enough disk space for world urban_s1' in res['failed'][0]['error']
    assert '1 MB free, up to 69 MB needed' in res['failed'][0]['error']
    assert not os.path.exists(str(tmp_path / 'ds' / 'urban_s1.h5'))


def test_bytes_needed_by_hand():
    from badgr_learning.settings import ExportSettings
    run = _plan(URBAN, duration_s=100.0).runs[0]
    # (100 s x 4 Hz + 1) steps x 96 x 128 x 3 B + 64 MiB = 401 x 36864 + 67108864
    assert runner.bytes_needed(run, ExportSettings()) == 401 * 36864 + 67108864


def test_verify_against_a_kept_manifest_needs_no_files(generated, scripted, tmp_path, capsys):
    kept = str(tmp_path / 'plan.manifest.json')
    shutil.copy(os.path.join(generated[0], 'manifest.json'), kept)
    plan_file = str(tmp_path / 'plan.yaml')
    with open(plan_file, 'w') as f:
        json.dump({'duration_s': DURATION_S, 'worlds': [URBAN]}, f)
    scratch = str(tmp_path / 'scratch')
    assert generate_main([plan_file, '--out', scratch, '--verify', '--manifest', kept]) == 0
    m = json.load(open(kept))
    m['files'][0]['sha256'] = '0' * 64     # a manifest another machine kind (or code) made
    json.dump(m, open(kept, 'w'))
    capsys.readouterr()
    assert generate_main([plan_file, '--out', scratch, '--verify', '--manifest', kept]) == 1
    assert 'urban_s1.h5: regenerated sha256' in capsys.readouterr().err


SMOKE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'config', 'generate_smoke')


def test_committed_smoke_manifest_is_the_smoke_plans():
    """config/generate_smoke.manifest.json has one entry per run of generate_smoke.yaml, made from that
    run's plan entry and the detector thresholds of config/detectors.yaml (a plan or threshold edited without
    regenerating its manifest fails here)."""
    from badgr_learning.generate.plan import load_plan
    from badgr_learning.settings import ExportSettings
    plan = load_plan(SMOKE + '.yaml')
    with open(SMOKE + '.manifest.json') as f:
        files = M.entries(json.load(f))
    assert sorted(files) == sorted(M.file_name(r) for r in plan.runs)
    for r in plan.runs:
        e = files[M.file_name(r)]
        assert e['source_sha256'] == r.digest(plan) and e['settings_sha256'] == ExportSettings().digest()
        assert e['steps'] > 0 and len(e['sha256']) == 64
        # the thresholds it was labelled with: badgr_drivers' detectors.yaml, for the run's detector only
        assert e['detectors'] == D.detector_thresholds(r.detector)
        assert set(e['detectors']) == {'bumpiness_labeller', r.detector + '_collision_detector'}


@pytest.mark.slow
def test_bound_cores_regenerate_the_committed_smoke_manifest(tmp_path):
    """generate --verify --manifest: the smoke plan (2 x 60 s, the real detectors) regenerates the committed
    files byte for byte (this machine kind: 2-core AMD EPYC, Mesa llvmpipe)."""
    pytest.importorskip('badgr_drivers.cores')
    assert generate_main([SMOKE + '.yaml', '--out', str(tmp_path / 'scratch'), '--verify', '--manifest',
                          SMOKE + '.manifest.json', '--jobs', '2']) == 0


def test_shards_into_one_folder_merge_into_one_manifest(scripted, tmp_path, capsys):
    d = str(tmp_path / 'ds')
    plan_file = str(tmp_path / 'plan.yaml')
    with open(plan_file, 'w') as f:
        json.dump({'duration_s': DURATION_S / 2, 'worlds': [URBAN, EMPTY]}, f)
    assert generate_main([plan_file, '--out', d, '--shard', '1/2', '--no-progress']) == 0
    # shard 1 of 2 holds run 1 (empty_s2) only: its own manifest; merging before shard 0 ran fails
    assert sorted(os.listdir(d)) == ['empty_s2.h5', 'manifest.shard-1-of-2.json']
    assert generate_main([plan_file, '--out', d, '--merge']) == 1
    assert 'MISSING: urban_s1: in no shard manifest' in capsys.readouterr().err
    assert generate_main([plan_file, '--out', d, '--shard', '0/2', '--no-progress']) == 0
    assert generate_main([plan_file, '--out', d, '--merge']) == 0
    merged = M.load(d)
    assert [e['file'] for e in merged['files']] == ['empty_s2.h5', 'urban_s1.h5']
    shards = [M.load(d, (k, 2))['files'][0] for k in (0, 1)]
    assert merged['total_steps'] == sum(e['steps'] for e in shards)


class FlipAt3s(ScriptedDetectors):
    """ScriptedDetectors that also report one flip (Collision kind FLIP) in the first scan after 3 s."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.flipped = False

    def scan(self, t, ranges):
        if t >= 3.0 and not self.flipped:
            self.flipped = True
            self.on_collision(t, True, 4)
            return
        super().scan(t, ranges)


def test_a_flip_resets_the_robot_to_a_random_pose_and_the_run_goes_on(monkeypatch, tmp_path):
    monkeypatch.setattr(D, 'RunDetectors', FlipAt3s)
    res = runner.generate(_plan(EMPTY, duration_s=8.0), str(tmp_path / 'ds'), jobs=1, progress=False,
                          log=lambda m: None)
    assert not res['failed'], res['failed']
    g = res['generated'][0]
    # one flip, one sim/reset done in-process; the collector waits for fresh inputs and drives on
    assert g['summary']['flips'] == 1 and g['summary']['sim_resets'] == 1
    with h5py.File(str(tmp_path / 'ds' / 'empty_s2.h5'), 'r') as f:
        st = f['stamp'][:]
        # steps before 3 s and after the reset are kept; none between the flip and the next DRIVING
        assert (st < 3.0).any() and (st > 3.5).any()
        assert f['episode'][:].max() >= 1


def test_fisheye_camera_renders_the_image_circle(scripted, tmp_path):
    plan = parse_plan({'duration_s': 3.0, 'camera': 'fisheye', 'worlds': [EMPTY]}, 'test plan')
    res = runner.generate(plan, str(tmp_path / 'ds'), jobs=1, progress=False, log=lambda m: None)
    assert not res['failed'], res['failed']
    with h5py.File(str(tmp_path / 'ds' / 'empty_s2.h5'), 'r') as f:
        img = f['image'][0]
        # 170-degree equidistant fisheye across the 160 px width (stored resized to 128): the image circle
        # (r = 80 px at 85 deg) leaves the corners black (r = hypot(80, 60) = 100 px: 106 deg), centre lit
        assert img[0, 0].max() == 0 and img[-1, -1].max() == 0
        assert img[48, 64].max() > 0
        assert json.loads(f.attrs['generate'])['run']['camera'] == 'fisheye'
