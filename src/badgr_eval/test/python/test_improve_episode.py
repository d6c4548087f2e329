"""One real round of the improve loop on a tiny configuration, once per collect.via: generate (the default)
or collect_many + export on the `wall` test world (2 chunks of 30 s of sim time), `train --init` from the
shipped default model for 4 steps on the starting data (one exported synthetic bag) + one new dataset
file, holdout = the other new file, then the runner on
a 1-pair 1-run experiment (the learned planner on `empty`), keep or reject. Asserted: every stage done with
its files, the holdout taken from the new place, keep / reject consistent with the episode records, and a
rerun skipping every stage. Nothing about wall time or the episodes' outcomes (they depend on the load).
Measured on the 2-core VM (ros alone): 82 s at a load average of ~1, 4 min 47 s at 6.7; at a load of
5.6-6.3, generate 54 s, ros 98 s."""
import json
import os
import shutil
import sys

import pytest

# slow: roslaunch of the whole stack (a ROS master per episode); left out of `make test-fast`.
pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(shutil.which("roslaunch") is None or not os.environ.get("ROS_PACKAGE_PATH"),
                                 reason="needs the built workspace (source scripts/env.sh)")]

HERE = os.path.dirname(os.path.abspath(__file__))
LEARNING_SRC = os.path.join(HERE, "..", "..", "..", "badgr_learning", "src")
if LEARNING_SRC not in sys.path:
    sys.path.insert(0, LEARNING_SRC)
from badgr_learning.model import model_horizon  # noqa: E402

MODEL = os.path.abspath(os.path.join(HERE, "..", "..", "..", "badgr_planner", "models", "default",
                                     "model.pt"))
HORIZON = model_horizon(MODEL)   # the loop's training config must match the model's contract

EXPERIMENT = dict(name="t_improve", world="empty", start=(0, 0, 0), goal=(6, 0),
                  method={"name": "badgr", "policy": "badgr"}, sim_time_cap_s=30, rtf=2)

LOOP = """
name: t_loop
model: %(model)s
data: data
rounds: 1
collect:
  worlds: [{type: wall, seed: 0, detector: lidar}]
  sim_time_s: 60
  chunk_s: 30
  min_free_gb: 1
  %(ros)s
export: {jobs: 1}
train:
  overrides: {horizon: %(horizon)d, steps: 4, batch_size: 8, eval_every: 1000, checkpoint_every: 1000,
              log_every: 2, eval_max_windows: 64, progress: false}
evaluate: {experiment: experiment.yaml}
"""


@pytest.fixture(scope="module", params=["generate", "ros"])
def loop(request, tmp_path_factory, experiment_yaml):
    from badgr_eval.improve import config, loop as L
    from badgr_learning import export as E
    from badgr_learning.synthetic import write_synthetic_bag
    root = tmp_path_factory.mktemp("improve")
    (root / "bags").mkdir()
    write_synthetic_bag(str(root / "bags" / "synthetic_old.bag"), duration_s=8.0, collisions=[(3.0, 3.5)])
    E.export([str(root / "bags")], str(root / "data"), jobs=1, progress=False)
    (root / "experiment.yaml").write_text(experiment_yaml(**EXPERIMENT))
    ros = "via: ros\n  rtf: 4" if request.param == "ros" else "via: generate"
    (root / "loop.yaml").write_text(LOOP % {"model": MODEL, "horizon": HORIZON, "ros": ros})
    cfg = config.load(str(root / "loop.yaml"))
    config.check_experiment(cfg)
    out = root / "out"
    lp = L.Loop(cfg, str(out), loop_path=str(root / "loop.yaml"))
    summary = lp.run()
    return {"root": root, "out": out, "summary": summary, "loop": lp, "cfg": cfg, "via": request.param}


def outcomes(d):
    rd = os.path.join(d, "records")
    recs = [json.load(open(os.path.join(rd, f))) for f in sorted(os.listdir(rd))]
    return sum(r["outcome"] == "goal" for r in recs), len(recs), sum(r["outcome"] == "error" for r in recs)


def test_round_runs_every_stage(loop):
    out, lp = loop["out"], loop["loop"]
    for k in ("round_00/evaluate", "round_01/collect", "round_01/export", "round_01/train",
              "round_01/evaluate", "round_01/decide"):
        assert lp.runner.manifest(k)["status"] == "done", k
    col = lp.runner.manifest("round_01/collect")["outputs"]
    if loop["via"] == "ros":
        runs = [os.path.basename(os.path.dirname(b["path"])) for b in col["bags"]]
        assert all(b["size"] > 0 for b in col["bags"])
    else:   # generate's files straight into the loop's dataset folder
        runs = [os.path.splitext(os.path.basename(f["path"]))[0] for f in col["files"]]
        assert all(os.path.dirname(f["path"]) == str(out / "dataset") for f in col["files"])
    assert runs == ["r01_wall_0_c00", "r01_wall_0_c01"]
    files = lp.runner.manifest("round_01/export")["outputs"]["files"]
    assert len(files) == 2 and all(f["round"] == 1 for f in files)
    assert all((out / "dataset" / f["file"]).is_file() for f in files)
    run = out / "round_01" / "train" / "run"
    for f in ("model.pt", "model.json", "model_state.pt", "metrics.json"):
        assert (run / f).is_file(), f
    metrics = json.load(open(str(run / "metrics.json")))
    new = sorted(f["file"] for f in files if f["steps"] > 0)
    # the holdout is the round's last new file; training saw the starting data and the other new file
    assert metrics["holdout_files"] == new[-1:]
    assert "synthetic_old.h5" in metrics["train_files"] and set(new[:-1]) <= set(metrics["train_files"])
    assert json.load(open(str(run / "model.json")))["config"]["steps"] == 4


def test_keep_or_reject_follows_the_records(loop):
    out, s = loop["out"], loop["summary"]
    (r,) = s["rounds"]
    before = outcomes(str(out / "round_00" / "evaluate"))
    after = outcomes(str(out / "round_01" / "evaluate"))
    assert before[1] == after[1] == 1                       # 1 pair x 1 run of the one badgr method
    assert (r["success_before"]["successes"], r["success_before"]["episodes"]) == before[:2]
    assert (r["success_after"]["successes"], r["success_after"]["episodes"]) == after[:2]
    keep = after[2] <= before[2] and after[0] >= before[0]
    assert r["kept"] == keep, r["reason"]
    assert s["final_model"] == (str(out / "round_01" / "train" / "run" / "model.pt") if keep else MODEL)
    exp = json.load(open(str(out / "round_01" / "evaluate" / "records" / os.listdir(
        str(out / "round_01" / "evaluate" / "records"))[0])))
    assert exp["model"] == str(out / "round_01" / "train" / "run" / "model.pt")
    for p in ("summary.json", "summary.md", "round_01/report.json", "round_01/report.md"):
        assert (out / p).is_file()


def test_rerun_skips_every_stage(loop):
    from badgr_eval.improve.loop import Loop
    lp = Loop(loop["cfg"], str(loop["out"]), loop_path=str(loop["root"] / "loop.yaml"))
    s = lp.run()
    assert lp.runner.ran == [] and len(lp.runner.skipped) == 6
    assert s["rounds"] == loop["summary"]["rounds"]
