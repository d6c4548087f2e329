"""generate.truth.metrics and scripts/detector_truth's argument checks, by hand on a recorded run written
here: 20 s at 50 Hz ground truth, 100 Hz IMU; the collector DRIVING forward at 1 m/s throughout, except a
reset (BACKING_UP) from 15 s; the body moves at 1 m/s with |w| 0.3 rad/s, except pinned from 5 to 8 s
(speed 0, |w| 0.02) and a 1-s stop from 11 to 12 s (shorter than the 2 s that counts as pinned). Thick grass
under the body from 4.5 to 8.5 s (the stuck one), 12.5-12.8 and 13.0-13.5 s (one patch crossed: its 0.2-s
gap is the centre on the edge) and 16-17 s (backing up: not an entry)."""
import json
import os

import numpy as np
import pytest

from badgr_learning.collector.state_machine import State
from badgr_learning.generate import truth
from badgr_sim.world import TERRAIN_IDS
from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))
dt_script = load_executable(os.path.join(HERE, "..", "..", "scripts", "detector_truth"), "detector_truth")


def _recorded():
    rec = truth._Recorder()
    tg = np.arange(0, 1000) * 0.02
    speed = np.where(((tg >= 5) & (tg < 8)) | ((tg >= 11) & (tg < 12)), 0.0, 1.0)
    thick = (((tg >= 4.5) & (tg < 8.5)) | ((tg >= 12.5) & (tg < 12.8)) | ((tg >= 13.0) & (tg < 13.5))
             | ((tg >= 16) & (tg < 17)))
    terrain = np.where(thick, TERRAIN_IDS["thick_grass"], TERRAIN_IDS["dirt"])
    rec.gt = list(zip(tg, speed, terrain))
    ti = np.arange(0, 2000) * 0.01
    w = np.where((ti >= 5) & (ti < 8), 0.02, 0.3)
    rec.imu = list(zip(ti, w))
    tt = np.arange(0, 200) * 0.1
    state = np.where(tt >= 15, int(State.BACKING_UP), int(State.DRIVING))
    rec.ticks = list(zip(tt, state, np.where(tt >= 15, -0.5, 1.0)))
    drv = int(State.DRIVING)
    # published: an impact onset at 4.0, a quiet onset at 6.0 (pinned: stopped), one at 10.0 (moving: a
    # false one), one at 16.0 (backing up: not counted); collision otherwise false
    pub = [(t, False, 0, False, drv) for t in np.arange(0, 15, 0.05)]
    for t0, kind, quiet in ((4.0, 2, False), (6.0, 3, True), (10.0, 3, True)):
        i = int(round(t0 / 0.05))
        pub[i] = (t0, True, kind, quiet, drv)
    pub.append((16.0, True, 3, True, int(State.BACKING_UP)))
    rec.pub = pub
    return rec


def test_pinned_time_onsets_and_gyro_windows_by_hand():
    m = truth.metrics(_recorded(), quiet_gyro_radps=0.06, min_cmd_speed_mps=0.2)
    # driving forward from 0 to 15 s (ticks every 0.1 s; 750 ground-truth samples of 0.02 s)
    assert m["driving_s"] == pytest.approx(15.0)
    # pinned 5-8 s counts (3 s >= 2 s); the 1-s stop at 11-12 s does not
    assert m["pinned_s"] == pytest.approx(3.0)
    # the quiet onset at 6 s came after 0.3 s at speed 0: stopped; at 10 s the body moved at 1 m/s
    assert m["quiet_onsets"] == {"quiet_stopped": 1, "quiet_moving": 1}
    # collision onsets while DRIVING: the impact and the two quiet (stuck) ones; the one backing up is not
    assert m["onsets"] == {"impact": 1, "stuck": 2, "flip": 0}
    # 1-s windows wholly inside the pinned stretch (ends 6.0 .. 8.0) read |w| 0.02
    assert m["gyro_pinned_p10_50_90"] == pytest.approx([0.02, 0.02, 0.02])
    # moving windows read 0.3 (none quiet) except the ones that overlap the pinned stretch's |w| 0.02
    assert m["gyro_moving_p10_50_90"][1] == pytest.approx(0.3)
    assert m["moving_windows_quiet"] == 0
    assert m["moving_windows"] > 50
    # thick grass: two entries while driving; the first ended by the stuck onset at 6.0 (1.5 s and 0.5 m
    # after the entry at 4.5: 1 m/s until 5, then pinned), the second crossed with no onset
    tg = m["thick_grass"]
    assert (tg["entries"], tg["crossed"], tg.get("stuck"), tg.get("impact")) == (2, 1, 1, None)
    assert tg["entry_to_stuck_s"] == pytest.approx([1.5])
    assert tg["entry_to_stuck_m"] == pytest.approx([0.5], abs=0.03)


def test_thick_grass_summary_counts_labels_within_the_horizon():
    s = dt_script.thick_summary({"entries": 5, "crossed": 1, "stuck": 4,
                                 "entry_to_stuck_s": [1.0, 2.5, 4.0, 8.0],
                                 "entry_to_stuck_m": [0.5, 1.0, 1.5, 2.0]}, horizon_s=3.0)
    assert (s["entries"], s["crossed"], s["stuck"], s["stuck_within_horizon"]) == (5, 1, 4, 2)
    assert s["entry_to_stuck_s_p10_50_90"][1] == pytest.approx(3.25)
    assert dt_script.thick_summary({"entries": 0, "crossed": 0}, 3.0)["entry_to_stuck_s_p10_50_90"] is None


def test_stretches_counts_only_long_runs():
    mask = [True] * 3 + [False] + [True] * 10 + [False] * 2 + [True] * 5
    assert truth._stretches(mask, 0.2, 2.0) == pytest.approx(2.0)      # only the 10-sample run (2.0 s)
    assert truth._stretches(mask, 0.2, 0.5) == pytest.approx(3.6)      # 10 + 5 + 3 samples


def test_set_overrides_are_checked_against_detectors_yaml():
    assert dt_script.parse_set(["imu_collision_detector.quiet_gyro_radps=0"]) == \
        {"imu_collision_detector": {"quiet_gyro_radps": 0.0}}
    cfg = dt_script.config_with({"imu_collision_detector": {"quiet_gyro_radps": 0.0}})
    assert cfg["imu_collision_detector"]["quiet_gyro_radps"] == 0.0
    with pytest.raises(ValueError, match="SECTION.NAME=VALUE"):
        dt_script.parse_set(["quiet_gyro_radps=0"])
    with pytest.raises(ValueError, match="not a threshold"):
        dt_script.config_with({"imu_collision_detector": {"quiet_gyro": 0.0}})
    with pytest.raises(ValueError, match="no section"):
        dt_script.config_with({"imu": {"quiet_gyro_radps": 0.0}})


def test_a_lidar_only_run_is_refused():
    from badgr_learning.generate.plan import parse_plan
    plan = parse_plan({"duration_s": 10, "worlds": [{"world": "urban", "seeds": [1], "detector": "lidar"}]},
                      "p")
    with pytest.raises(ValueError, match="needs the IMU detector"):
        truth.truth_run(plan.runs[0], plan)


def test_the_command_runs_its_worlds_in_worker_processes(capsys):
    # the pool's job must pickle to the workers however the script is loaded (rosrun runs it through
    # catkin's wrapper, the test through load_executable): a 10-s run of the wall world
    pytest.importorskip("mujoco")
    pytest.importorskip("badgr_drivers.cores", reason="needs the built workspace (source scripts/env.sh)")
    assert dt_script.main(["wall:0", "--duration-s", "10", "--jobs", "1"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    run, total = json.loads(lines[0]), json.loads(lines[-1])
    assert total["runs"] == 1 and total["overrides"] == {}
    assert 0.0 < run["driving_s"] <= 10.0 and total["driving_s"] == round(run["driving_s"], 1)
