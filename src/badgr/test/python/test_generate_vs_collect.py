"""`generate` against a ROS collection of the same world and seed (slow: about 2 min on 2 cores).

`roslaunch badgr collect.launch` (sim node, detector nodelets, collector, recorder) runs off-road world 1
for 120 s of sim time at rtf 2, its bags are exported; `generate` runs the same world, seed and duration
in-process, with the detectors' bound cores. The two runs are the same random process but not the same
sample path (ROS delivers messages with latencies the in-process run does not have, so the trajectories
part after the first collision), so their label rates are compared within sampling error: the kept
fraction of the 4 Hz grid while driving (the steps of resets and collisions left out: how many there are
follows the path, 0.56 of the whole grid against 0.88 on one fresh clone, 12 collisions against 4) within
0.15, collisions per kept step within 3 Poisson standard errors (+ 0.005); the files' arrays and
attributes are export's. The bumpy fraction is not compared: it is the share of the path on rough
terrain, so once the paths part it follows which terrain each drove on (0.60 against 0.35 on one fresh
clone, within 0.15 on others); both must label some steps bumpy and some not. That the labels themselves
are the same is the label-equivalence test (one bag through the bound cores and through the nodelets:
identical events).
"""
import glob
import json
import math
import os
import subprocess

import h5py
import pytest

WORLD, SEED, DURATION_S, DETECTOR = 'offroad', 1, 120.0, 'imu'


def _rates(entries):
    def total(k):
        return sum(e['stats'][k] for e in entries)
    steps = total('steps')
    driving = total('grid_steps') - total('dropped_not_driving') - total('dropped_in_collision')
    return {'kept': steps / max(driving, 1), 'steps': steps,
            'collisions': sum(e['stats']['collisions'] for e in entries),
            'bumpy': sum(e['stats']['bumpy'] for e in entries) / max(steps, 1)}


@pytest.mark.slow
def test_generate_label_rates_agree_with_a_ros_collection(tmp_path):
    pytest.importorskip('badgr_drivers.cores')
    from badgr_learning.export import export
    from badgr_learning.generate import runner
    from badgr_learning.generate.plan import parse_plan
    from badgr_msgs.ports import free_port, own_master_env
    bags, ros_ds, gen_ds = (str(tmp_path / d) for d in ('bags', 'ros', 'gen'))
    port = free_port()
    env = own_master_env(port, str(tmp_path / 'ros_home'))
    subprocess.run(['roslaunch', '-p', str(port), 'badgr', 'collect.launch', 'world:=' + WORLD,
                    'seed:=%d' % SEED, 'detector:=' + DETECTOR, 'duration:=%g' % DURATION_S, 'rtf:=2',
                    'data_dir:=' + bags, 'output:=log'], env=env, check=False, timeout=900,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    assert glob.glob(os.path.join(bags, '*.bag')), 'the collection recorded no bag'
    res = export([bags], ros_ds, jobs=1, progress=False)
    assert not res['failed'], res['failed']
    plan = parse_plan({'duration_s': DURATION_S,
                       'worlds': [{'world': WORLD, 'seeds': [SEED], 'detector': DETECTOR}]})
    gen = runner.generate(plan, gen_ds, jobs=1, progress=False, log=lambda m: None)
    assert not gen['failed'], gen['failed']
    ros, new = _rates(res['manifest']['files']), _rates(gen['manifest']['files'])
    print('ROS collection', ros, 'generate', new)
    assert abs(ros['kept'] - new['kept']) <= 0.15
    assert 0.0 < ros['bumpy'] < 1.0 and 0.0 < new['bumpy'] < 1.0, (ros, new)
    se = math.sqrt(ros['collisions'] / ros['steps'] ** 2 + new['collisions'] / new['steps'] ** 2)
    assert abs(ros['collisions'] / ros['steps'] - new['collisions'] / new['steps']) <= 3 * se + 0.005
    ros_file = sorted(glob.glob(os.path.join(ros_ds, '*.h5')))[0]
    gen_file = os.path.join(gen_ds, '%s_s%d.h5' % (WORLD, SEED))
    with h5py.File(ros_file, 'r') as a, h5py.File(gen_file, 'r') as b:
        assert sorted(a.keys()) == sorted(b.keys())
        assert all((a[k].dtype, a[k].shape[1:]) == (b[k].dtype, b[k].shape[1:]) for k in a.keys())
        # export keeps the bag's CameraInfo as `camera`; generate's file names its camera in `generate`
        # (the run and the sim overrides): the same camera either way (badgr_learning.camera); generate's file
        # also records its detectors' thresholds (`detectors`)
        assert sorted(set(b.attrs) - {'generate', 'detectors'}) == sorted(set(a.attrs) - {'camera'})
        from badgr_learning import camera as C
        assert C.same(C.normalise(json.loads(a.attrs['camera'])),
                      C.from_generate_spec(json.loads(b.attrs['generate']))), \
            (a.attrs['camera'], b.attrs['generate'])
