"""collect_many: plan validation, sim time counted from closed bags, resume skips complete runs."""

import json
import os
import runpy
import types

import pytest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts', 'collect_many')


@pytest.fixture
def cm():
    """The executable's functions (runpy: it has no .py suffix and is not a module of a package)."""
    pytest.importorskip('rosbag')
    return types.SimpleNamespace(**runpy.run_path(SCRIPT, run_name='collect_many'))


def write(tmp_path, text):
    p = tmp_path / 'plan.yaml'
    p.write_text(text)
    return str(p)


def test_plan_defaults_and_relative_world(cm, tmp_path):
    runs = cm.load_plan(write(tmp_path, 'rtf: 3\nruns:\n  - {name: a, world: urban, duration: 60}\n'
                                        '  - {name: b, world: w/x.yaml, duration: 60, seed: 4, rtf: 2}\n'))
    assert runs[0]['seed'] == 0 and runs[0]['detector'] == 'lidar' and runs[0]['rtf'] == 3
    assert runs[1]['world'] == str(tmp_path / 'w' / 'x.yaml') and runs[1]['rtf'] == 2
    assert runs[0]['camera_model'] == runs[1]['camera_model'] == 'pinhole'
    runs = cm.load_plan(write(tmp_path, 'camera_model: fisheye\nruns:\n'
                                        '  - {name: a, world: urban, duration: 60}\n'
                                        '  - {name: b, world: urban, duration: 60, camera_model: pinhole}\n'))
    assert [r['camera_model'] for r in runs] == ['fisheye', 'pinhole']


@pytest.mark.parametrize('text, needle', [
    ('runs:\n  - {name: a, world: urban, duration: 60, speed: 2}\n', 'unknown key speed'),
    ('runs:\n  - {name: a, world: urban}\n', 'missing key duration'),
    ('runs:\n  - {name: a, world: urban, duration: 1}\n  - {name: a, world: urban, duration: 1}\n',
     'duplicate name a'),
    ('jobs: 3\nruns: []\n', 'unknown key jobs'),
    ('runs:\n  - {name: a, world: urban, duration: 60, camera_model: fish}\n', "camera_model 'fish'"),
])
def test_plan_errors_name_the_key(cm, tmp_path, text, needle):
    with pytest.raises(SystemExit) as e:
        cm.load_plan(write(tmp_path, text))
    assert needle in str(e.value)


def test_committed_plans_collect_each_world_once_and_no_evaluation_world(cm):
    # Every collection plan of config/ loads, no world (type, seed, camera) is collected by two plans or
    # twice, and none is an evaluation world (the experiments use seeds >= 100) or the improve loop's
    # (offroad_dense 9 and 10): a model must never be judged on a world it was trained on.
    import glob
    import rospkg
    config = os.path.join(rospkg.RosPack().get_path('badgr_learning'), 'config')   # the plans of its datasets
    plans = sorted(glob.glob(os.path.join(config, 'collect_plan_*.yaml')))
    assert len(plans) >= 4
    seen = {}
    for plan in plans:
        for run in cm.load_plan(plan):
            world = (run['world'], run['seed'], run['camera_model'])   # each camera collects a world once
            assert world not in seen, '%s in %s and %s' % (world, seen[world], plan)
            seen[world] = plan
            assert run['seed'] < 100 and world not in {('offroad_dense', 9), ('offroad_dense', 10)}, world


def test_recorded_time_counts_closed_bags_only(cm, tmp_path):
    import rosbag
    import rospy
    from std_msgs.msg import Int32
    run = tmp_path / 'run'
    run.mkdir()
    for k, (t0, t1) in enumerate(((10.0, 70.0), (70.0, 100.5))):   # 60 s + 30.5 s of messages
        with rosbag.Bag(str(run / ('r_%d.bag' % k)), 'w') as b:
            b.write('x', Int32(1), rospy.Time.from_sec(t0))
            b.write('x', Int32(2), rospy.Time.from_sec(t1))
    (run / 'r_2.bag.active').write_bytes(b'partial')   # an open split: not counted, not touched
    assert cm.recorded_s(str(run)) == pytest.approx(90.5)
    assert (run / 'r_2.bag.active').read_bytes() == b'partial'


def test_complete_run_is_skipped_without_launching(cm, tmp_path, monkeypatch):
    run_dir = tmp_path / 'a'
    run_dir.mkdir()
    (run_dir / 'COMPLETE').write_text(json.dumps({'name': 'a'}))
    monkeypatch.setattr(cm.subprocess, 'Popen', lambda *a, **k: pytest.fail('launched a complete run'))
    msg = cm.run_one({'name': 'a', 'world': 'empty', 'seed': 0, 'detector': 'lidar', 'duration': 60,
                      'rtf': 4}, str(tmp_path), {'flag': False, 'procs': set()})
    assert 'skipped' in msg
