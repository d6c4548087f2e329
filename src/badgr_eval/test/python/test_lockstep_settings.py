"""Lockstep in experiments, without ROS: the YAML's lockstep and latency_s, what reaches navigate.launch, and
the record's lockstep, latency_s and rtf_achieved."""
import pytest

from badgr_eval import experiment as X

SIM = {"gps_origin_lat_deg": 37.915021, "gps_origin_lon_deg": -122.334439, "gps_noise_m": 0.5,
       "gps_bias_m": 1.0}
PLANNER = {"rate": 4.0, "goal_radius_m": 2.0, "alpha_bumpy": 1.0, "gamma": 50.0, "lockstep": False}


def minimal(**over):
    raw = {"worlds": [{"type": "empty", "seed": 0, "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}],
           "methods": [{"name": "naive", "policy": "naive"}]}
    raw.update(over)
    return raw


def check(raw):
    return X.validate(raw, sim=SIM, planner=PLANNER)


def test_real_time_is_the_default_and_has_no_latency():
    exp = check(minimal())
    assert exp["lockstep"] is False and exp["latency_s"] is None and exp["rtf"] == 2.0


def test_lockstep_runs_uncapped_with_the_default_latency():
    exp = check(minimal(lockstep=True))
    # no rtf in lockstep: 0 (as fast as the machine computes) for the experiment and every method
    assert exp["lockstep"] is True and exp["latency_s"] == X.LOCKSTEP_LATENCY_S == 0.05
    assert exp["rtf"] == 0.0 and exp["methods"][0]["rtf"] == 0.0
    assert check(minimal(lockstep=True, latency_s=0))["latency_s"] == 0.0


@pytest.mark.parametrize("raw, key, needle", [
    (minimal(lockstep="yes"), "lockstep", "expected true or false"),
    (minimal(latency_s=0.05), "latency_s", "only used with lockstep: true"),
    (minimal(lockstep=True, latency_s=-0.01), "latency_s", "must be >= 0"),
    (minimal(lockstep=True, latency_s=2), "latency_s", "must be <= 1"),
    (minimal(lockstep=True, rtf=4), "rtf", "not used with lockstep: true"),
    (minimal(lockstep=True, methods=[{"policy": "naive", "rtf": 1}]), "methods[0].rtf",
     "not used with lockstep: true"),
    (minimal(methods=[{"policy": "naive", "planner": {"lockstep": True}}]), "methods[0].planner.lockstep",
     "set by the runner"),
])
def test_bad_lockstep_settings_name_their_key(raw, key, needle):
    with pytest.raises(X.ExperimentError) as e:
        check(raw)
    assert str(e.value).startswith(key + ":") and needle in str(e.value), str(e.value)


def spec_of(tmp_path, **over):
    from badgr_eval import runner
    exp = check(minimal(**over))
    files = runner.prepare(exp, str(tmp_path))
    (ep,) = X.episodes(exp)
    return runner.build_spec(exp, ep, str(tmp_path), files, "tok", SIM)


def test_launch_command_passes_lockstep_and_latency(tmp_path):
    from badgr_eval.episode import launch_command
    spec = spec_of(tmp_path, lockstep=True, latency_s=0.1)
    cmd = launch_command(spec, 23456)
    assert "lockstep:=true" in cmd and "latency_s:=0.1" in cmd and "rtf:=0" in cmd
    assert spec["record"]["lockstep"] is True and spec["record"]["latency_s"] == 0.1
    # real time: the command is the one before lockstep existed (no lockstep or latency arg)
    cmd = launch_command(spec_of(tmp_path / "rt"), 23456)
    assert not [c for c in cmd if c.startswith(("lockstep:=", "latency_s:="))] and "rtf:=2" in cmd


def test_record_carries_lockstep_latency_and_the_achieved_rtf(tmp_path):
    from badgr_eval.episode import Episode
    spec = spec_of(tmp_path, lockstep=True)
    ep = Episode(spec)
    ep.mon.on_ground_truth(0.0, 0.0, 0.0)
    ep.mon.on_plan(0.0)
    ep.wall_start = 100.0                       # monotonic [s] at the first plan
    ep.mon.on_ground_truth(6.0, 1.0, 0.0)
    ep.mon.fail("stopped here")
    ep.wall_end = 102.0                         # 6 s of sim time in 2 s of wall time: 3.0
    rec = ep._record(99.0, 60.0)
    assert rec["lockstep"] is True and rec["latency_s"] == 0.05 and rec["rtf_achieved"] == 3.0
    # without an end (no outcome seen) there is no ratio
    ep.wall_end = None
    assert ep.rtf_achieved() is None


def test_note_wall_marks_the_start_and_the_outcome_once(tmp_path, monkeypatch):
    from badgr_eval import episode
    ep = episode.Episode(spec_of(tmp_path))
    clock = iter([10.0, 11.0, 12.0, 13.0])
    monkeypatch.setattr(episode.time, "monotonic", lambda: next(clock))
    ep._note_wall()                              # no plan yet: nothing
    assert ep.wall_start is None
    ep.mon.on_plan(0.0)
    ep._note_wall()                              # the first plan: 10.0
    ep._note_wall()                              # no outcome yet; the start stays
    ep.mon.fail("x")
    ep._note_wall()                              # the outcome: 11.0
    ep._note_wall()
    assert (ep.wall_start, ep.wall_end) == (10.0, 11.0)
