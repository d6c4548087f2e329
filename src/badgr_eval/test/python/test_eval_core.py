"""badgr_eval's ROS-free core: experiment validation, seeds, sharding, outcome classification from
synthetic ground truth, summary arithmetic, the pair generator."""
import math
import os

import pytest

from badgr_eval import experiment as X
from badgr_eval import pairs as P
from badgr_eval import summary as S
from badgr_eval.outcome import (STATE_PLANNING, STATE_RECOVERING, STATE_STOPPED, STATE_TRAPPED,
                                EpisodeMonitor)
from badgr_sim import world as W

SIM = {"gps_origin_lat_deg": 37.915021, "gps_origin_lon_deg": -122.334439, "gps_noise_m": 0.5,
       "gps_bias_m": 1.0}
PLANNER = {"rate": 4.0, "goal_radius_m": 2.0, "alpha_bumpy": 1.0, "alpha_pos": 1.0, "gamma": 50.0}


def minimal(**over):
    raw = {"worlds": [{"type": "empty", "seed": 0, "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}],
           "methods": [{"name": "naive", "policy": "naive"}]}
    raw.update(over)
    return raw


def check(raw, **kw):
    return X.validate(raw, sim=SIM, planner=PLANNER, **kw)


# ------------------------------------------------------------------------------------------- validation
def test_minimal_experiment_gets_documented_defaults():
    exp = check(minimal())
    assert exp["runs"] == 1 and exp["sim_time_cap_s"] == 120.0 and exp["rtf"] == 2.0
    assert exp["goal_radius_m"] == 2.0                     # the planner's goal_radius_m
    # 95 % radius of the GPS error: hypot(0.5, 1.0) = 1.1180 m per axis, * sqrt(-2 ln 0.05) = 2.4477
    assert exp["gps_allowance_m"] == pytest.approx(2.737, abs=1e-3)
    assert exp["worlds"][0]["name"] == "empty_0"
    assert exp["worlds"][0]["pairs"][0] == {
        "start": {"x": 0.0, "y": 0.0, "yaw": 0.0}, "goal": {"x": 6.0, "y": 0.0}, "note": ""}


@pytest.mark.parametrize("raw, key", [
    (minimal(runz=3), "runz"),
    (minimal(runs=0), "runs"),
    (minimal(rtf="fast"), "rtf"),
    (minimal(worlds=[]), "worlds"),
    (minimal(worlds=[{"type": "moon", "pairs": [{"start": [0, 0], "goal": [6, 0]}]}]), "worlds[0].type"),
    (minimal(worlds=[{"type": "empty", "world": "a.yaml", "pairs": []}]), "worlds[0]"),
    (minimal(worlds=[{"type": "empty", "pairs": [{"start": [0, 0, 0], "goal": "far"}]}]),
     "worlds[0].pairs[0].goal"),
    (minimal(worlds=[{"type": "empty", "pairs": [{"start": {"x": 0}, "goal": [6, 0]}]}]),
     "worlds[0].pairs[0].start.y"),
    (minimal(worlds=[{"type": "wall", "pairs": [{"start": [0, 0, 0], "goal": [3.1, 0]}]}]),
     "worlds[0].pairs[0].goal"),                              # inside the wall
    (minimal(worlds=[{"type": "thick_grass", "pairs": [{"start": [4, 0, 0], "goal": [-4, 0]}]}]),
     "worlds[0].pairs[0].start"),                             # on thick grass
    (minimal(methods=[{"name": "x", "policy": "teleport"}]), "methods[0].policy"),
    (minimal(methods=[{"policy": "naive", "planner": {"seed": 3}}]), "methods[0].planner.seed"),
    (minimal(methods=[{"policy": "naive", "planner": {"gama": 3}}]), "methods[0].planner.gama"),
    (minimal(methods=[{"policy": "naive"}, {"policy": "naive"}]), "methods[1].name"),
    (minimal(detector="sonar"), "detector"),
])
def test_bad_key_gives_one_line_naming_it(raw, key):
    with pytest.raises(X.ExperimentError) as e:
        check(raw)
    msg = str(e.value)
    assert "\n" not in msg
    assert msg.startswith(key + ":") or msg.startswith(key + "."), msg


def test_world_yaml_path_is_relative_to_the_experiment_file(tmp_path):
    (tmp_path / "w").mkdir()
    W.save(W.generate("wall", 0), str(tmp_path / "w" / "mywall.yaml"))
    (tmp_path / "e.yaml").write_text(
        "worlds:\n  - world: w/mywall.yaml\n    pairs: [{start: [0, 0, 0], goal: [-4, 0]}]\n"
        "methods: [{policy: naive, model: m/model.pt}]\n")
    exp = X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)
    assert exp["name"] == "e"
    assert exp["worlds"][0]["name"] == "mywall"
    assert exp["worlds"][0]["source"]["world"] == str(tmp_path / "w" / "mywall.yaml")
    assert exp["methods"][0]["model"] == str(tmp_path / "m" / "model.pt")


def test_model_paths_expand_environment_variables(tmp_path, monkeypatch):
    text = "worlds:\n  - type: wall\n    pairs: [{start: [0, 0, 0], goal: [-4, 0]}]\n" \
           "methods: [{policy: badgr, model: '${SI_MODELS}/a/model.pt'},\n" \
           "          {name: b, policy: badgr, model: $SI_REL/m.pt}]\n"
    (tmp_path / "e.yaml").write_text(text)
    monkeypatch.setenv("SI_MODELS", "/models")
    monkeypatch.setenv("SI_REL", "rel")
    exp = X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)
    # absolute after expansion as given; relative ones against the experiment file, as any path
    assert [m["model"] for m in exp["methods"]] == ["/models/a/model.pt", str(tmp_path / "rel" / "m.pt")]
    monkeypatch.delenv("SI_MODELS")
    with pytest.raises(X.ExperimentError, match=r"methods\[0\].model: .*SI_MODELS.*variable not set"):
        X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)


def test_model_paths_substitute_find_as_roslaunch(tmp_path):
    # a model shipped in a package, named as a launch file names it
    import rospkg
    text = "worlds:\n  - type: wall\n    pairs: [{start: [0, 0, 0], goal: [-4, 0]}]\n" \
           "methods: [{policy: badgr, model: '$(find badgr_planner)/models/general/model.pt'}]\n"
    (tmp_path / "e.yaml").write_text(text)
    exp = X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)
    assert exp["methods"][0]["model"] == os.path.join(rospkg.RosPack().get_path("badgr_planner"), "models",
                                                      "general", "model.pt")
    (tmp_path / "e.yaml").write_text(text.replace("badgr_planner", "no_such_pkg"))
    with pytest.raises(X.ExperimentError, match=r"methods\[0\].model: .*no ROS package no_such_pkg"):
        X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)


def test_load_prefixes_the_file_name(tmp_path):
    (tmp_path / "e.yaml").write_text("worlds: 3\nmethods: []\n")
    with pytest.raises(X.ExperimentError, match=r"e.yaml: worlds: expected a non-empty list"):
        X.load(str(tmp_path / "e.yaml"), sim=SIM, planner=PLANNER)


# ---------------------------------------------------------------------------------------- seeds, shards
def test_seeds_depend_on_the_run_only():
    exp = check(minimal(runs=3, seed=100, methods=[{"policy": "naive"}, {"policy": "lidar"}],
                        worlds=[{"type": "empty", "pairs": [{"start": [0, 0, 0], "goal": [6, 0]},
                                                            {"start": [0, 0, 0], "goal": [-6, 0]}]}]))
    eps = X.episodes(exp)
    assert len(eps) == 2 * 3 * 2
    assert len({e["id"] for e in eps}) == len(eps)
    for e in eps:
        assert (e["noise_seed"], e["planner_seed"]) == (101 + e["run"], 10101 + e["run"])
    # runs differ in both seeds; noise and planner streams never share a seed within an experiment
    seeds = [X.derive_seeds(0, r) for r in range(50)]
    assert len({s[0] for s in seeds}) == 50 and not ({s[0] for s in seeds} & {s[1] for s in seeds})
    assert X.episodes(exp) == eps                              # deterministic


def test_select_methods_keeps_only_the_named_ones():
    exp = check(minimal(runs=2, methods=[{"policy": "naive"}, {"policy": "lidar"}, {"policy": "badgr"}],
                        worlds=[{"type": "empty", "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}]))
    eps = X.episodes(exp)
    got = X.select_methods(eps, exp, ["lidar", "naive"])
    assert [e["method"] for e in got] == ["naive", "lidar"] * 2      # order kept, badgr dropped
    assert X.select_methods(eps, exp, None) == eps
    with pytest.raises(X.ExperimentError, match="--methods: no method 'foo'"):
        X.select_methods(eps, exp, ["foo"])


@pytest.mark.parametrize("n", [1, 2, 3, 7, 30])
def test_shards_partition_the_episodes(n):
    items = list(range(25))
    shards = [X.shard(items, k, n) for k in range(1, n + 1)]
    assert sorted(sum(shards, [])) == items
    assert sum(len(s) for s in shards) == len(items)
    assert max(len(s) for s in shards) - min(len(s) for s in shards) <= 1
    assert shards == [X.shard(items, k, n) for k in range(1, n + 1)]


@pytest.mark.parametrize("text", ["0/3", "4/3", "1", "a/b", "1/0", ""])
def test_bad_shard(text):
    with pytest.raises(X.ExperimentError, match="--shard"):
        X.parse_shard(text)


# ----------------------------------------------------------------------------------------------- outcome
def drive(mon, t0, t1, v=(1.0, 0.0), p0=(0.0, 0.0), hz=50.0, **gt):
    """Ground truth at hz from t0 to t1 moving at v [m/s] from p0; returns the last position."""
    n = int(round((t1 - t0) * hz))
    x, y = p0
    for i in range(n + 1):
        t = t0 + i / hz
        x, y = p0[0] + v[0] * (t - t0), p0[1] + v[1] * (t - t0)
        mon.on_ground_truth(t, x, y, **gt)
    return x, y


def plans(mon, t0, t1, hz=4.0, **kw):
    n = int(round((t1 - t0) * hz))
    for i in range(n):
        mon.on_plan(t0 + i / hz, **kw)


def test_goal_records_true_distance_time_path_and_terrain():
    mon = EpisodeMonitor((10.0, 0.0), goal_radius_m=2.0, gps_allowance_m=1.0)
    drive(mon, 0.0, 1.0, v=(0, 0))            # before the planner's first plan: not part of the episode
    mon.on_plan(1.0)
    x, _ = drive(mon, 1.0, 3.0, terrain=0)    # 2 m on concrete
    drive(mon, 3.0, 8.0, p0=(x, 0.0), terrain=1)   # 5 m on grass
    mon.on_bumpiness(4.0, 0.1)
    mon.on_bumpiness(5.0, 0.3)
    mon.on_plan(8.0, goal_reached=True, goal_distance_m=1.9)
    r = mon.result()
    assert r["outcome"] == "goal"
    assert r["goal_true_distance_m"] == pytest.approx(3.0, abs=0.01)   # at x = 7: 10 - 7
    assert r["success_gt"] is True                                   # 3.0 <= 2.0 + 1.0
    assert r["time_to_goal_s"] == pytest.approx(7.0)
    assert r["path_length_m"] == pytest.approx(7.0, abs=0.05)
    assert r["terrain_fraction"]["concrete"] == pytest.approx(2 / 7, abs=0.02)
    assert r["terrain_fraction"]["grass"] == pytest.approx(5 / 7, abs=0.02)
    assert r["bumpiness_mean_radps"] == pytest.approx(0.2)
    assert r["path"][0] == [0.0, 0.0] and r["path"][-1] == [7.0, 0.0]
    assert all(0.099 < math.hypot(b[0] - a[0], b[1] - a[1]) < 0.13 for a, b in zip(r["path"], r["path"][1:]))
    mon.on_ground_truth(9.0, 8.0, 0.0, in_contact=True)                # after the outcome: ignored
    assert mon.result()["outcome"] == "goal"


def test_goal_far_from_the_true_goal_is_not_a_ground_truth_success():
    mon = EpisodeMonitor((10.0, 0.0), goal_radius_m=2.0, gps_allowance_m=1.0)
    mon.on_plan(0.0)
    drive(mon, 0.0, 5.0)
    mon.on_plan(5.0, state=3)                 # STATE_GOAL_REACHED alone counts too
    r = mon.result()
    assert r["outcome"] == "goal" and r["goal_true_distance_m"] == pytest.approx(5.0)
    assert r["success_gt"] is False           # 5.0 > 2.0 + 1.0


def test_first_contact_is_a_collision():
    mon = EpisodeMonitor((10.0, 0.0))
    mon.on_plan(0.0)
    x, _ = drive(mon, 0.0, 2.0)
    mon.on_ground_truth(2.02, x, 0.0, in_contact=True, contact_geom="wall")
    r = mon.result()
    assert r["outcome"] == "collision" and "wall" in r["reason"]
    assert r["collisions"] == [{"t_s": 2.02, "x": 2.0, "y": 0.0, "geom": "wall"}]
    assert r["sim_time_s"] == pytest.approx(2.02)


def test_flip_is_a_collision():
    mon = EpisodeMonitor((10.0, 0.0))
    mon.on_plan(0.0)
    drive(mon, 0.0, 1.0)
    mon.on_ground_truth(1.1, 1.0, 0.0, flipped=True)
    assert mon.outcome == "collision" and "flipped" in mon.reason


def test_standing_still_for_the_window_is_trapped_but_slow_progress_is_not():
    mon = EpisodeMonitor((30.0, 0.0), trapped_window_s=20.0, trapped_distance_m=0.5)
    mon.on_plan(0.0)
    x, _ = drive(mon, 0.0, 3.0)                      # 3 m, then stuck at x = 3
    drive(mon, 3.0, 22.4, v=(0, 0), p0=(x, 0.0))
    assert mon.outcome is None      # at 22.4 s: at 2.4 s it was at x = 2.4, 0.6 m from x = 3 now
    drive(mon, 22.4, 23.5, v=(0, 0), p0=(x, 0.0))
    # first 20-s window with less than 0.5 m: from t = 2.75 s (x = 2.75, sampled every 0.25 s) to 22.75 s
    assert mon.outcome == "trapped" and "20 s" in mon.reason
    assert mon.result()["sim_time_s"] == pytest.approx(22.75, abs=0.05)

    slow = EpisodeMonitor((30.0, 0.0), trapped_window_s=20.0, trapped_distance_m=0.5, sim_time_cap_s=100.0)
    slow.on_plan(0.0)
    drive(slow, 0.0, 60.0, v=(0.03, 0.0))            # 0.6 m per 20 s > 0.5 m
    assert slow.outcome is None


def test_planner_declared_trapped_by_state_or_log():
    mon = EpisodeMonitor((30.0, 0.0))
    mon.on_plan(0.0)
    drive(mon, 0.0, 1.0)
    mon.on_plan(1.0, state=STATE_TRAPPED, stop_reason="no free path after a full turn")
    assert mon.outcome == "trapped" and "full turn" in mon.reason
    old = EpisodeMonitor((30.0, 0.0))
    old.on_plan(0.0)
    drive(old, 0.0, 1.0)
    old.on_log(1.0, "planner: trapped: no collision-free path after a full rotation; stopped")
    assert old.outcome == "trapped"


def test_recoveries_are_counted_once_per_episode_of_recovery():
    mon = EpisodeMonitor((30.0, 0.0))
    for t, s in ((0.0, STATE_PLANNING), (0.25, STATE_RECOVERING), (0.5, STATE_RECOVERING),
                 (0.75, STATE_PLANNING), (1.0, STATE_RECOVERING)):
        mon.on_plan(t, state=s)
    assert mon.result()["recoveries"] == 2


def test_timeout_at_the_sim_time_cap():
    mon = EpisodeMonitor((100.0, 0.0), sim_time_cap_s=30.0)
    mon.on_plan(5.0)
    drive(mon, 5.0, 34.9, v=(0.5, 0.0))
    assert mon.outcome is None
    drive(mon, 34.9, 35.1, v=(0.5, 0.0), p0=(14.95, 0.0))
    assert mon.outcome == "timeout" and mon.result()["sim_time_s"] == pytest.approx(30.0, abs=0.05)


def test_stale_inputs_for_long_are_an_error_and_short_stops_are_counted():
    mon = EpisodeMonitor((100.0, 0.0), stale_error_s=10.0)
    plans(mon, 0.0, 2.0)
    mon.on_plan(2.0, state=STATE_STOPPED, stop_reason="stale inputs: camera 0.8 s")
    mon.on_plan(3.0, state=STATE_STOPPED, stop_reason="stale inputs: camera 1.8 s")
    plans(mon, 3.5, 5.0)                              # fresh again: one stop
    assert mon.outcome is None and mon.result()["stale_input_stops"] == 1
    mon.on_plan(5.0, state=STATE_STOPPED, stop_reason="stale inputs: gps 1.6 s")
    drive(mon, 5.0, 15.1, v=(0.0, 0.0))
    assert mon.outcome == "error" and "stale inputs for 10.0 s" in mon.reason and "gps" in mon.reason
    assert mon.result()["stale_input_stops"] == 2


def test_stale_inputs_from_the_log_while_plan_state_is_not_filled_in():
    mon = EpisodeMonitor((100.0, 0.0), stale_error_s=10.0)
    plans(mon, 0.0, 1.0)
    for t in (1.0, 3.0, 5.0, 7.0, 9.0, 11.0):        # the planner's warning, throttled to one per 2 s
        mon.on_log(t, "planner: stopped: stale inputs: camera 2.0 s old (max 0.5 s)")
    assert mon.outcome == "error" and "camera" in mon.reason


def test_planner_rate_from_plan_stamps():
    mon = EpisodeMonitor((100.0, 0.0))
    plans(mon, 0.0, 10.0, hz=2.5)                     # 25 plans over 9.6 s: 24 / 9.6 = 2.5 Hz
    assert mon.planner_rate_hz() == pytest.approx(2.5)


# ------------------------------------------------------------------------------------------------ summary
def test_wilson_interval_by_hand():
    # k = 5, n = 25, z = 1.96: p = 0.2, z^2 = 3.8416; centre = (0.2 + 3.8416 / 50) / (1 + 3.8416 / 25)
    # = 0.276832 / 1.153664 = 0.239959; half = 1.96 sqrt(0.2 * 0.8 / 25 + 3.8416 / 2500) / 1.153664
    # = 1.96 * sqrt(0.0064 + 0.00153664) / 1.153664 = 1.96 * 0.089089 / 1.153664 = 0.151358
    lo, hi = S.wilson(5, 25)
    assert lo == pytest.approx(0.0886, abs=5e-4) and hi == pytest.approx(0.3913, abs=5e-4)
    # k = n = 25: centre = (1 + 0.076832) / 1.153664 = 0.933403, half = 1.96 * sqrt(0.00153664) / 1.153664
    # = 0.066597: (0.8668, 1)
    lo, hi = S.wilson(25, 25)
    assert lo == pytest.approx(0.8668, abs=5e-4) and hi == pytest.approx(1.0)
    assert S.wilson(0, 0) == (0.0, 1.0)


def rec(method, outcome, bump=None, ttg=None, gt=True, world="w", path_m=None):
    return {"episode": "%s_%s_%s" % (method, outcome, bump), "method": method, "world": world,
            "outcome": outcome, "bumpiness_mean_radps": bump, "time_to_goal_s": ttg,
            "success_gt": gt, "experiment": "e", "path_length_m": path_m}


def test_summary_counts_and_means_over_successful_runs():
    recs = [rec("a", "goal", 0.1, 10.0, path_m=20.0), rec("a", "goal", 0.3, 20.0, gt=False, path_m=22.0),
            rec("a", "collision", 0.9, path_m=6.0), rec("a", "trapped", path_m=4.0), rec("a", "timeout"),
            rec("a", "error"), rec("b", "goal", 0.2, 5.0, path_m=21.0)]
    s = S.summarize(recs)
    a = s["methods"]["a"]
    assert {k: a[k] for k in ("n", "success", "collision", "trapped", "timeout", "error", "success_gt")} == \
        {"n": 6, "success": 2, "collision": 1, "trapped": 1, "timeout": 1, "error": 1, "success_gt": 1}
    # bumpiness over the two successes: mean 0.2, sample std sqrt(((0.1-0.2)^2 + (0.3-0.2)^2) / 1) = 0.1414
    assert a["bumpiness_mean"] == pytest.approx(0.2) and a["bumpiness_std"] == pytest.approx(0.1414, abs=1e-4)
    assert a["time_to_goal_mean"] == pytest.approx(15.0)
    assert s["methods"]["b"]["bumpiness_std"] == 0.0 and s["methods"]["b"]["n"] == 1
    assert list(s["methods"]) == ["a", "b"] and s["errors"][0]["episode"].startswith("a_error")
    # distance travelled over every run with a path, whatever its end: (20 + 22 + 6 + 4) / 4 = 13, sample
    # std sqrt((49 + 81 + 49 + 81) / 3) = 9.31
    assert a["distance_mean_m"] == pytest.approx(13.0)
    assert a["distance_std_m"] == pytest.approx(9.31, abs=0.01)
    md = S.markdown(s)
    row = "| a | 6 | 2/6 (0.10-0.70) | 1/6 | 1 | 1 | 1 | 1 | 0.200 +- 0.141 | 15.0 +- 7.1 | - | 13.0 +- 9.3 |"
    assert row in md


def test_reproduction_against_the_reference_wilson_interval():
    # reference 10/25: p = 0.4, centre = (0.4 + 3.8416 / 50) / 1.153664 = 0.413315, half = 1.96 sqrt(0.4 *
    # 0.6 / 25 + 3.8416 / 2500) / 1.153664 = 1.96 * 0.105527 / 1.153664 = 0.179282: (0.2340, 0.5926)
    ref = S.summarize([rec("a", "goal", ttg=1.0)] * 10 + [rec("a", "trapped")] * 15
                      + [rec("b", "goal", ttg=1.0)] * 25)
    assert ref["methods"]["a"]["success_wilson95"] == pytest.approx([0.2340, 0.5926], abs=1e-4)
    # a: 6/25 = 0.24 inside; b: 23/25 = 0.92 inside b's (0.8668, 1); c is not in the reference
    rerun = S.summarize([rec("a", "goal")] * 6 + [rec("a", "collision")] * 19 + [rec("b", "goal")] * 23
                        + [rec("b", "trapped")] * 2 + [rec("c", "goal")])
    rows, ok = S.reproduce(rerun, ref)
    assert ok and rows["a"]["within"] and rows["b"]["within"] and rows["c"]["within"] is None
    md = S.reproduce_markdown(rows, ok, "ref/summary.json")
    assert "| a | 6/25 | 10/25 | 0.23-0.59 | yes |" in md and "not in the reference" in md
    # 5/25 = 0.20 below 0.2340, 15/25 = 0.60 above 0.5926: not reproduced
    for k in (5, 15):
        rerun = S.summarize([rec("a", "goal")] * k + [rec("a", "trapped")] * (25 - k))
        rows, ok = S.reproduce(rerun, ref)
        assert not ok and rows["a"]["within"] is False
        assert "| **no** |" in S.reproduce_markdown(rows, ok, "r")
    # nothing shared is not a reproduction
    rows, ok = S.reproduce(S.summarize([rec("c", "goal")]), ref)
    assert not ok


def test_summary_reference_exit_codes(tmp_path):
    import json
    from badgr_eval import cli
    run = tmp_path / "run"
    (run / "records").mkdir(parents=True)
    for i, o in enumerate(["goal"] * 2 + ["trapped"] * 8):
        r = rec("a", o, ttg=1.0 if o == "goal" else None)
        r["episode"] = "e%02d" % i
        (run / "records" / ("e%02d.json" % i)).write_text(json.dumps(r))
    ref = tmp_path / "ref.json"
    # reference 8/10: Wilson (0.49, 0.94); the run's 2/10 lies outside: exit 3, reproduction.md says so
    ref.write_text(json.dumps(S.summarize([rec("a", "goal")] * 8 + [rec("a", "trapped")] * 2)))
    assert cli.summary_main([str(run), "--no-figures", "--reference", str(ref)]) == 3
    assert "NOT reproduced: 0 of 1" in (run / "reproduction.md").read_text()
    ref.write_text(json.dumps(S.summarize([rec("a", "goal")] * 3 + [rec("a", "trapped")] * 7)))
    assert cli.summary_main([str(run), "--no-figures", "--reference", str(ref)]) == 0
    assert "reproduced: 1 of 1" in (run / "reproduction.md").read_text()
    ref.write_text("[1, 2]")
    assert cli.summary_main([str(run), "--no-figures", "--reference", str(ref)]) == 2
    assert cli.summary_main([str(run), "--no-figures", "--reference", str(tmp_path / "missing.json")]) == 2


def test_methods_figure(tmp_path):
    recs = [rec("a", "goal", 0.1, 10.0, path_m=20.0), rec("a", "collision", path_m=6.0),
            rec("b", "trapped", path_m=3.0)]
    from badgr_eval import figures as F
    s = S.summarize(recs)
    p = F.draw_methods(s["methods"], str(tmp_path / "fig_methods.png"))
    assert os.path.getsize(p) > 5000 and not os.path.exists(p + ".tmp.png")


# -------------------------------------------------------------------------------------------------- pairs
@pytest.fixture(scope="module")
def offroad():
    w = W.generate("offroad", 3)
    return w, P.propose(w, n=4, seed=3)


def test_offroad_pairs_are_hard_and_valid(offroad):
    world, pairs = offroad
    assert len(pairs) == 4
    terrain = W.terrain_map(world)
    for p in pairs:
        (sx, sy, syaw), (gx, gy) = p["start"], p["goal"]
        d = math.hypot(gx - sx, gy - sy)
        assert 20.0 - 0.3 <= d <= 35.0 + 0.3
        assert W.is_free(world, sx, sy, terrain=terrain) and W.is_free(world, gx, gy, terrain=terrain)
        assert syaw == pytest.approx(math.atan2(gy - sy, gx - sx), abs=1e-3)    # facing the goal
        prof = P.line_profile(world, terrain, (sx, sy), (gx, gy))
        assert prof["obstacles"] or prof["terrain"].get("thick_grass", 0) >= 0.04
        assert p["free_route_m"] >= d - 0.5                                     # a route exists
        # the first 4 m ahead of the start are clear (exact geometry, not the search grid): no obstacle
        # within the robot's radius of the line, no thick grass
        u = ((gx - sx) / d, (gy - sy) / d)
        ahead = P.line_profile(world, terrain, (sx, sy), (sx + 3.9 * u[0], sy + 3.9 * u[1]))
        assert not ahead["obstacles"] and "thick_grass" not in ahead["terrain"], (p, ahead)
    starts = [p["start"] for p in pairs]
    assert all(math.hypot(a[0] - b[0], a[1] - b[1]) >= 4.0 for i, a in enumerate(starts) for b in starts[:i])


def test_pairs_are_deterministic_per_seed(offroad):
    world, pairs = offroad
    assert P.propose(world, n=4, seed=3) == pairs
    assert P.propose(world, n=4, seed=4) != pairs


def test_urban_pairs_have_a_paved_and_a_grass_route():
    world = W.generate("urban", 11)
    pairs = P.propose(world, n=3, seed=11)
    assert len(pairs) == 3
    terrain = W.terrain_map(world)
    for p in pairs:
        (sx, sy, _), (gx, gy) = p["start"], p["goal"]
        for x, y in ((sx, sy), (gx, gy)):
            assert P.terrain_at(world, terrain, x, y) == W.CONCRETE
        assert P.line_profile(world, terrain, (sx, sy), (gx, gy))["terrain"]["grass"] >= 0.2
        assert p["paved_route_m"] >= math.hypot(gx - sx, gy - sy) - 0.5


def test_merging_records_of_different_worlds_under_one_name_is_refused(tmp_path):
    import json
    for name, digest in (("a", "111"), ("b", "222")):
        (tmp_path / name).mkdir()
        r = dict(rec("m", "goal", 0.1, 1.0), episode="e_" + name, world_digest=digest)
        (tmp_path / name / "e.json").write_text(json.dumps(r))
    assert len(S.load_records([str(tmp_path / "a")])[0]) == 1
    with pytest.raises(ValueError, match="world w differs"):
        S.load_records([str(tmp_path / "a"), str(tmp_path / "b")])


def test_a_resumed_run_refuses_a_changed_world(tmp_path):
    from badgr_eval import runner
    exp = check(minimal())
    files = runner.prepare(exp, str(tmp_path))
    assert runner.prepare(exp, str(tmp_path)) == files            # same world: fine
    exp["worlds"][0]["world"]["obstacles"].append(W.generate("wall", 0)["obstacles"][-1])
    with pytest.raises(X.ExperimentError, match="differs from world empty_0"):
        runner.prepare(exp, str(tmp_path))


def test_launch_args_and_override_file_of_a_method(tmp_path):
    import yaml
    from badgr_eval import runner
    from badgr_eval.episode import launch_command
    exp = check(minimal(methods=[{"name": "nb", "policy": "badgr", "model": "/m/model.pt",
                                  "planner": {"alpha_bumpy": 0.0, "gamma": 7.0}}]))
    files = runner.prepare(exp, str(tmp_path))
    (ep,) = X.episodes(exp)
    spec = runner.build_spec(exp, ep, str(tmp_path), files, "tok", SIM)
    cmd = launch_command(spec, 23456)
    assert cmd[:5] == ["roslaunch", "-p", "23456", "badgr", "navigate.launch"]
    # navigate.launch sets alpha_bumpy as a <param> after loading the override YAML: it must be a launch arg
    assert "alpha_bumpy:=0.0" in cmd and "policy:=badgr" in cmd and "model:=/m/model.pt" in cmd
    assert "world:=%s" % files["empty_0"] in cmd and files["empty_0"].startswith("/")
    assert "start:=0.0000,0.0000,0.0000" in cmd and "noise_seed:=1" in cmd and "planner_seed:=10001" in cmd
    # the goal 6 m east of the GPS origin: lon0 + 6 / (R_normal cos(lat0) pi / 180) = -122.33437077
    assert "goal:=37.915021000,-122.334370767" in cmd
    over = [c for c in cmd if c.startswith("planner_override:=")][0].split(":=", 1)[1]
    assert yaml.safe_load(open(over)) == {"gamma": 7.0}
    assert not [c for c in cmd if c.startswith("record:=")]                 # no bag unless asked
    spec = runner.build_spec(exp, ep, str(tmp_path), files, "tok", SIM, bags=True)
    assert "record:=%s" % (tmp_path / "bags" / (ep["id"] + ".bag")) in launch_command(spec, 23456)


def test_error_reason_names_the_dead_process_and_the_first_fatal_line(tmp_path):
    from badgr_eval.episode import Episode
    spec = {"token": "t", "work_dir": str(tmp_path), "goal": {"x": 1.0, "y": 0.0}, "goal_radius_m": 2.0,
            "gps_allowance_m": 2.7, "sim_time_cap_s": 10.0, "trapped_window_s": 20.0,
            "trapped_distance_m": 0.5, "stale_error_s": 10.0}
    ep = Episode(spec)
    # roslaunch's output when a required nodelet refuses to start (colour codes included, as written)
    (tmp_path / "launch.log").write_text(
        "\x1b[31m[FATAL] [1797410590.113449127]: planner refuses to start: model file /x/model.pt does not "
        "exist\x1b[0m\n"
        "\x1b[31m[FATAL] [1797410590.114338985]: Failed to load nodelet '/planner` of type `P`\x1b[0m\n"
        "\x1b[31m=====REQUIRED process [planner-7] has died!\n"
        "process has died [pid 7312, exit code 255, cmd /usr/lib/nodelet/nodelet load x].\n")

    class Done:
        def poll(self):
            return 0
    ep.launch = Done()
    reason = ep._failure_reason()
    assert reason.startswith("launch exited (code 0); process died: planner-7 (exit 255); first error: "
                             "FATAL planner refuses to start: model file /x/model.pt does not exist")
    assert "last error: FATAL Failed to load nodelet" in reason
