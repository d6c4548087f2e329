"""Real episodes of the runner on the tiny test worlds, one of each outcome, with records and the summary
checked (roslaunch of the whole stack: sim, detectors, planner). Nothing about wall time is asserted; the
runner's own wall guard (60 s + 4 x cap / rtf) is the only limit, and each episode waits on conditions."""
import json
import os
import shutil

import pytest

# slow: roslaunch of the whole stack (a ROS master per episode); left out of `make test-fast`.
pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(shutil.which("roslaunch") is None or not os.environ.get("ROS_PACKAGE_PATH"),
                                 reason="needs the built workspace (source scripts/env.sh)")]

EXPERIMENTS = {
    # naive policy, straight 6 m east on empty concrete: the planner reports the goal
    "goal": dict(name="t_goal", world="empty", start=(0, 0, 0), goal=(6, 0),
                 method={"name": "naive", "policy": "naive"}),
    # naive straight at a goal behind the wall (near face 3 m ahead); planner radius 0.5 m so the GPS error
    # (up to ~2.7 m) cannot end the run before contact: the chassis touches the wall
    "collision": dict(name="t_collision", world="wall", start=(0, 0, 0), goal=(5.6, 0),
                      method={"name": "naive", "policy": "naive", "planner": {"goal_radius_m": 0.5}}),
    # naive into the thick grass (x 2..6 m): the robot stalls and moves < 0.5 m in 20 s
    "trapped": dict(name="t_trapped", world="thick_grass", start=(0, 0, 0), goal=(7, 0), sim_time_cap_s=80,
                    method={"name": "naive", "policy": "naive"}),
    # the learned policy with a model file that does not exist: the planner refuses to start
    "error": dict(name="t_error", world="empty", start=(0, 0, 0), goal=(6, 0),
                  method={"name": "broken", "policy": "badgr", "model": "no_such_dir/model.pt"}),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory, experiment_yaml):
    from badgr_eval import runner
    root = tmp_path_factory.mktemp("eval")
    out = {}
    for outcome, kw in EXPERIMENTS.items():
        path = root / ("%s.yaml" % outcome)
        path.write_text(experiment_yaml(**kw))      # sim_time_cap_s 40 and rtf 4 unless given
        d = root / ("out_%s" % outcome)
        # the goal episode also records its bag (run --bags)
        records, skipped = runner.run_experiment(str(path), str(d), progress=False, bags=outcome == "goal")
        assert skipped == 0 and len(records) == 1
        out[outcome] = (str(path), str(d), records[0])
    yield out
    import psutil
    from badgr_eval import procs
    mine = "badgr_eval-%d-" % os.getpid()          # the runner's token prefix in this process
    assert not [p for p in psutil.process_iter() if procs.has_token(p, mine, prefix=True)
                and p.pid != os.getpid()], "processes of an episode outlived it"


def load_record(d):
    (name,) = os.listdir(os.path.join(d, "records"))
    with open(os.path.join(d, "records", name)) as f:
        return json.load(f)


def test_goal_episode(runs):
    _, d, r = runs["goal"]
    assert r == load_record(d)
    assert r["outcome"] == "goal", r["reason"]
    assert r["success_gt"] and r["goal_true_distance_m"] <= r["goal_radius_m"] + r["gps_allowance_m"]
    assert r["world"] == "empty_0" and r["method"] == "naive"
    assert (r["noise_seed"], r["planner_seed"]) == (1, 10001)
    # 6 m ahead, stopped within 2 m (GPS) of it: at least 6 - 2 - 2.74 m driven, east, on concrete
    assert 1.2 < r["path_length_m"] < 8.0 and r["path"][-1][0] > 1.2
    assert r["terrain_fraction"] == {"concrete": 1.0}
    assert 0 < r["time_to_goal_s"] <= r["sim_time_s"] + 0.5 and r["collisions"] == []
    assert r["bumpiness_samples"] > 0 and r["bumpiness_mean_radps"] < 0.1      # flat concrete
    assert r["planner_rate_hz"] == pytest.approx(4.0, rel=0.15)             # the 4 Hz control rate
    s = json.load(open(os.path.join(d, "summary.json")))
    m = s["methods"]["naive"]
    assert (m["n"], m["success"], m["success_gt"], m["collision"], m["error"]) == (1, 1, 1, 0, 0)
    assert m["bumpiness_mean"] == pytest.approx(r["bumpiness_mean_radps"], abs=1e-4)
    assert m["time_to_goal_mean"] == pytest.approx(r["time_to_goal_s"], abs=0.01)
    md = open(os.path.join(d, "summary.md")).read()
    assert "| naive | 1 | 1/1 (0.21-1.00) |" in md                  # Wilson(1, 1): 0.2065 .. 1
    assert os.path.getsize(os.path.join(d, "fig_empty_0.png")) > 1000
    assert os.path.isfile(os.path.join(d, "worlds", "empty_0.yaml"))
    assert not os.path.exists(os.path.join(d, "work", r["episode"]))    # logs of a clean episode removed
    # what made it: this checkout's commit, the YAML's hash, the date the episode ended; naive has no model
    p = r["provenance"]
    assert len(p["git"]["commit"]) == 40 and p["lockstep"] is False and p["cpu"]["cores"] >= 1
    assert p["method"]["name"] == "naive" and p["method"]["model_sha256"] is None
    assert p["date_utc"].endswith("Z") and s["provenance"]["episodes_utc"] == [p["date_utc"]] * 2
    assert "## Provenance" in md


def test_goal_episode_bag(runs):
    """run --bags: navigate.launch's recorder closed DIR/bags/<episode>.bag with the camera, the plans and
    odometry of the whole run (what plan_frames reads)."""
    import rosbag
    _, d, r = runs["goal"]
    path = os.path.join(d, "bags", r["episode"] + ".bag")
    assert os.path.isfile(path) and not os.path.exists(path + ".active")
    with rosbag.Bag(path) as bag:
        counts = {t.lstrip("/"): n.message_count for t, n in bag.get_type_and_topic_info().topics.items()}
        first, last = {}, {}
        for topic, _, t in bag.read_messages():
            first.setdefault(topic.lstrip("/"), t.to_sec())
            last[topic.lstrip("/")] = t.to_sec()
    assert set(counts) == {"camera/image_raw", "camera/camera_info", "planner/plan", "odometry/filtered"}
    # the whole run: one plan per control step (4 Hz) over the episode's sim time, give or take start-up
    assert counts["planner/plan"] >= 0.5 * r["planning_steps"]
    # every topic covers the run, not only its start or end. How many of each the recorder keeps is its
    # own business: under load it subscribes to one topic seconds after another (CI: 131 images, 102
    # camera_info) and drops from a full queue, so counts of a pair are not compared
    for topic in counts:
        assert last[topic] - first[topic] >= 0.5 * r["time_to_goal_s"], topic


def test_collision_episode(runs):
    _, d, r = runs["collision"]
    assert r["outcome"] == "collision", r["reason"]
    assert r["collisions"][0]["geom"] == "wall"
    # base_link stops 0.254 m (chassis front) short of the wall's face at x = 3.0: contact near x = 2.75
    # (the naive policy aims at the GPS goal, so it may meet the wall (y -3 .. 3 m) off the centre line)
    assert 2.4 < r["collisions"][0]["x"] < 3.0 and abs(r["collisions"][0]["y"]) < 3.0
    assert r["planner"] == {"goal_radius_m": 0.5}


def test_trapped_episode(runs):
    _, d, r = runs["trapped"]
    assert r["outcome"] == "trapped", r["reason"]
    assert r["path"][-1][0] > 1.7 and r["path"][-1][0] < 3.0     # stuck just inside the patch (x = 2)
    assert r["sim_time_s"] >= 20.0


def test_error_episode(runs):
    _, d, r = runs["error"]
    assert r["outcome"] == "error", r
    assert "no_such_dir/model.pt" in r["reason"] and "planner" in r["reason"], r["reason"]
    assert os.path.isfile(os.path.join(r["logs"], "launch.log"))        # kept for an error
    s = json.load(open(os.path.join(d, "summary.json")))
    assert s["methods"]["broken"]["error"] == 1 and s["errors"][0]["episode"] == r["episode"]
    m = r["provenance"]["method"]                  # a learned policy's model hashed; this one is missing
    assert m["policy"] == "badgr" and m["model"].endswith("no_such_dir/model.pt")
    assert m["model_sha256"] is None


def test_rerun_skips_finished_episodes_and_summary_merges_dirs(runs, tmp_path):
    from badgr_eval import runner, summary
    path, d, r = runs["goal"]
    records, skipped = runner.run_experiment(path, d, progress=False)
    assert records == [] and skipped == 1
    s = summary.write([runs[k][1] for k in ("goal", "collision", "trapped", "error")], str(tmp_path))
    assert s["episodes"] == 4
    assert s["methods"]["naive"]["n"] == 3 and s["methods"]["naive"]["success"] == 1
    assert s["methods"]["naive"]["collision"] == 1 and s["methods"]["naive"]["trapped"] == 1
    assert sorted(s["by_world"]) == ["empty_0", "thick_grass_0", "wall_0"]
    # one map per world, and the methods side by side (naive and "broken", the error run)
    assert {f for f in os.listdir(str(tmp_path)) if f.startswith("fig_")} == \
        {"fig_empty_0.png", "fig_thick_grass_0.png", "fig_wall_0.png", "fig_methods.png"}
    assert "![methods](fig_methods.png)" in open(os.path.join(str(tmp_path), "summary.md")).read()
