"""The improve loop (badgr_eval.improve): its stages, manifests and resume (no ROS, no simulator: the stages
are small fakes), keep / reject by the evaluation, the holdout, and the loop YAML's validation (one error
naming the key, exit status 2)."""
import json
import os
import shutil
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
LEARNING_SRC = os.path.join(HERE, "..", "..", "..", "badgr_learning", "src")
if LEARNING_SRC not in sys.path:
    sys.path.insert(0, LEARNING_SRC)

from badgr_eval.cli import improve_main  # noqa: E402
from badgr_eval.improve import config, loop as L  # noqa: E402
from badgr_eval.improve.decide import decide  # noqa: E402
from badgr_eval.improve.errors import LoopError, Refused  # noqa: E402
from badgr_eval.improve.holdout import pick_holdout  # noqa: E402
from badgr_learning.stage_engine import file_ref  # noqa: E402
from badgr_learning.fileio import sha256_json  # noqa: E402
from badgr_learning.model import model_horizon  # noqa: E402

SHIPPED = os.path.join(HERE, "..", "..", "..", "badgr_planner", "models", "default", "model.json")
SHIPPED_H = model_horizon(SHIPPED)   # the loop's training config must match the model's contract


def _set_json(path, **kv):
    with open(str(path)) as f:
        d = json.load(f)
    d.update(kv)
    with open(str(path), "w") as f:
        json.dump(d, f)


class Kill(BaseException):
    """A simulated kill -9 in the middle of a stage (BaseException: nothing in the loop catches it)."""


class Fakes:
    """Stage callables that record their calls. The fake evaluation's success per model is ``success``
    (keyed by the model file's content), out of 5 episodes."""

    def __init__(self, success, kill_at=None):
        self.success = success
        self.kill_at = kill_at          # (round, stage): raise Kill there once, after writing a partial file
        self.calls = []

    def _maybe_kill(self, rnd, stage, ctx):
        with open(os.path.join(ctx.work_dir, "partial"), "w") as f:
            f.write("work in progress")
        if self.kill_at == (rnd, stage):
            self.kill_at = None
            raise Kill()

    def collect(self, loop, rnd, ctx):
        self.calls.append((rnd, "collect", ctx.resume))
        self._maybe_kill(rnd, "collect", ctx)
        if ctx.inputs.get("via") == "generate":     # generate: one file per run in the loop's dataset folder
            os.makedirs(ctx.inputs["dataset_dir"], exist_ok=True)
            files = []
            for run in ctx.inputs["plan"]:
                p = os.path.join(ctx.inputs["dataset_dir"], run["name"] + ".h5")
                with open(p, "w") as f:
                    f.write("generated %s seed %d" % (run["name"], run["seed"]))
                files.append(file_ref(p))
            return {"files": files, "sim_time_s": 60.0 * len(files)}
        bags = []
        for run in ctx.inputs["plan"]:
            p = os.path.join(ctx.work_dir, run["name"] + ".bag")
            with open(p, "w") as f:
                f.write("bag %s seed %d" % (run["name"], run["seed"]))
            bags.append({"path": p, "size": os.path.getsize(p)})
        return {"bags": bags, "sim_time_s": 60.0 * len(bags)}

    def export(self, loop, rnd, ctx):
        self.calls.append((rnd, "export", ctx.resume))
        self._maybe_kill(rnd, "export", ctx)
        if "generated" in ctx.inputs:       # generate's files, passed through
            files = [{"file": os.path.basename(g["path"]), "round": e["round"], "steps": 40, "collisions": 3,
                      "source_sha256": "d" + g["path"][-12:], "settings_sha256": "x", "sha256": g["sha256"]}
                     for e in ctx.inputs["generated"] for g in e["files"]]
            return {"files": files, "failed": []}
        files = [{"file": os.path.basename(b["path"])[:-4] + ".h5", "round": e["round"], "steps": 40,
                  "collisions": 3, "source_sha256": "s" + b["path"][-12:], "settings_sha256": "x"}
                 for e in ctx.inputs["bags"] for b in e["bags"]]
        return {"files": files, "failed": []}

    def train(self, loop, rnd, ctx):
        self.calls.append((rnd, "train", ctx.resume))
        self._maybe_kill(rnd, "train", ctx)
        p = os.path.join(ctx.work_dir, "model.pt")
        with open(p, "w") as f:
            f.write("model of round %d" % rnd)
        return {"model": file_ref(p), "metrics": {"loss": 0.5 / rnd, "collision": {"auc": 0.9}}}

    def evaluate(self, loop, rnd, ctx):
        self.calls.append((rnd, "evaluate", ctx.resume))
        self._maybe_kill(rnd, "evaluate", ctx)
        with open(ctx.inputs["model"]["path"]) as f:
            k = self.success[f.read()]
        return {"methods": {"badgr": {"n": 5, "success": k, "success_gt": k, "error": 0}}}

    def stages(self):
        return {"collect": self.collect, "export": self.export, "train": self.train,
                "evaluate": self.evaluate}

    def called(self, stage=None):
        return [(r, s) for r, s, _ in self.calls if stage in (None, s)]


@pytest.fixture
def setup(tmp_path):
    """A valid loop: a model dir (dummy weights, the shipped model.json), a one-file dataset and an
    experiment."""
    import h5py
    import numpy as np
    m = tmp_path / "model"
    m.mkdir()
    (m / "model.pt").write_text("starting model")
    (m / "model_state.pt").write_text("weights")
    shutil.copyfile(SHIPPED, str(m / "model.json"))
    d = tmp_path / "data"
    d.mkdir()
    with h5py.File(str(d / "old.h5"), "w") as f:
        f["image"] = np.zeros((4, 96, 128, 3), np.uint8)
        f["stamp"] = np.arange(4) * 0.25
        f.attrs["dt"] = 0.25
    (d / "manifest.json").write_text(json.dumps({"format": "badgr-dataset-manifest", "total_steps": 4,
                                                 "files": [{"file": "old.h5", "steps": 4}]}))
    (tmp_path / "exp.yaml").write_text("name: t\nworlds: []\nmethods:\n  - {name: badgr, policy: badgr}\n"
                                       "  - {name: naive, policy: naive}\n")
    raw = {"model": "model/model.pt", "data": "data", "rounds": 2,
           "collect": {"worlds": [{"type": "wall", "seed": 0}], "sim_time_s": 60, "chunk_s": 30},
           "train": {"overrides": {"steps": 3, "horizon": SHIPPED_H}}, "evaluate": {"experiment": "exp.yaml"}}
    return tmp_path, raw


def make(tmp_path, raw):
    import yaml
    p = tmp_path / "loop.yaml"
    p.write_text(yaml.safe_dump(raw))
    return str(p), config.load(str(p))


def run(tmp_path, raw, fakes, out="out", disk_free=10 ** 12):
    path, cfg = make(tmp_path, raw)
    usage = type("U", (), {"free": disk_free})
    loop = L.Loop(cfg, str(tmp_path / out), stages=fakes.stages(), loop_path=path, log=lambda m: None,
                  disk_usage=lambda p: usage)
    return loop.run(), loop


# starting model 2/5; round 1's model 3/5 (kept: better); round 2's model 1/5 (rejected: worse)
SUCCESS = {"starting model": 2, "model of round 1": 3, "model of round 2": 1}


@pytest.mark.parametrize("via", ["generate", "ros"])
def test_two_rounds_keep_better_reject_worse(setup, via):
    tmp, raw = setup
    raw["collect"]["via"] = via
    f = Fakes(SUCCESS)
    s, loop = run(tmp, raw, f)
    assert f.called() == [(0, "evaluate")] + [(r, st) for r in (1, 2)
                                              for st in ("collect", "export", "train", "evaluate")]
    r1, r2 = s["rounds"]
    assert r1["kept"] and r1["reason"].startswith("kept: not worse, success 3/5 (candidate) vs 2/5")
    assert not r2["kept"] and r2["reason"].startswith("rejected: worse, success 1/5 (candidate) vs 3/5")
    assert s["final_model_round"] == 1 and s["final_model"].endswith("round_01/train/model.pt")
    # round 2 fine-tunes from the kept model and holds out its own new bag (2 chunks of 30 s: one trained
    # on, one held out)
    m2 = loop.runner.manifest("round_02/train")
    assert m2["inputs"]["init"]["path"].endswith("round_01/train/model.pt")
    assert m2["inputs"]["config"]["holdout_bags"] == ["r02_wall_0_c01"]
    chunks = {"bags": 2} if via == "ros" else {"generated_runs": 2}
    assert r2["data_added"] == dict(chunks, sim_time_s=120.0, files=2, steps=80, collisions=6,
                                    holdout_files=["r02_wall_0_c01.h5"])
    # export of round 2 sees both rounds' bags (export itself skips the old ones) or generated files
    exp_in = loop.runner.manifest("round_02/export")["inputs"]
    assert [e["round"] for e in exp_in["bags" if via == "ros" else "generated"]] == [1, 2]
    col_in = loop.runner.manifest("round_02/collect")["inputs"]
    if via == "generate":
        # generate labels as it writes: the collect stage's inputs hold the camera and the export settings;
        # the train stage's loop files their content's sha256
        assert (col_in["via"], col_in["camera"], col_in["settings"]) == ("generate", "pinhole", None)
        assert col_in["dataset_dir"] == str(tmp / "out" / "dataset")
        assert all("rtf" not in p for p in col_in["plan"])
        assert sorted(os.listdir(str(tmp / "out" / "dataset"))) == [
            "r01_wall_0_c00.h5", "r01_wall_0_c01.h5", "r02_wall_0_c00.h5", "r02_wall_0_c01.h5"]
        assert all(len(lf["sha256"]) == 64 for lf in m2["inputs"]["loop_files"])
    else:
        assert set(col_in) == {"plan"} and all(p["rtf"] == 4.0 for p in col_in["plan"])
        assert all("sha256" not in lf for lf in m2["inputs"]["loop_files"])
    assert ("| %s | 2 (120 s of sim time) |" % ("bags" if via == "ros" else "generated runs")) in \
        (tmp / "out" / "round_02" / "report.md").read_text()
    assert (r2["success_before"]["successes"], r2["success_after"]["successes"]) == (3, 1)
    out = tmp / "out"
    for p in ("summary.json", "summary.md", "loop.yaml", "round_01/report.json", "round_01/report.md",
              "round_02/report.md"):
        assert (out / p).is_file(), p
    md = (out / "summary.md").read_text()
    assert "| 1 | 80 | 6 | 0.500 | 0.900 | 2/5 | 3/5 | kept |" in md
    assert "| 2 | 80 | 6 | 0.250 | 0.900 | 3/5 | 1/5 | rejected |" in md
    # every stage's manifest: done, with its inputs' digest
    for k in ("round_00/evaluate", "round_01/collect", "round_02/decide"):
        m = loop.runner.manifest(k)
        assert m["status"] == "done" and m["inputs_sha256"] == sha256_json(m["inputs"])


def test_rerun_of_a_finished_loop_runs_nothing(setup):
    tmp, raw = setup
    f = Fakes(SUCCESS)
    s1, _ = run(tmp, raw, f)
    n = len(f.calls)
    s2, loop = run(tmp, raw, f)
    assert len(f.calls) == n and loop.runner.ran == []
    assert s2["rounds"] == s1["rounds"] and s2["final_model"] == s1["final_model"]


@pytest.mark.parametrize("stage", ["collect", "export", "train", "evaluate"])
@pytest.mark.parametrize("rnd", [1, 2])
def test_kill_inside_a_stage_resumes_there_without_redoing_finished_stages(setup, stage, rnd):
    tmp, raw = setup
    ref, _ = run(tmp, raw, Fakes(SUCCESS), out="ref")           # the same loop, never interrupted
    f = Fakes(SUCCESS, kill_at=(rnd, stage))
    with pytest.raises(Kill):
        run(tmp, raw, f)
    before = f.called()
    assert before[-1] == (rnd, stage)
    m = json.load(open(str(tmp / "out" / ("round_%02d" % rnd) / (stage + ".stage.json"))))
    assert m["status"] == "running"
    s, loop = run(tmp, raw, f)
    after = f.called()[len(before):]
    # the killed stage runs again first, resuming (its partial work kept), then only what never ran
    assert after[0] == (rnd, stage) and f.calls[len(before)][2] is True
    assert not set(after) & set(before[:-1]), "a finished stage ran again"
    assert sorted(set(before[:-1]) | set(after)) == sorted(ref_calls())
    assert len(after) == len(set(after))
    # the same decisions and reasons as the run that was never interrupted
    assert [(r["kept"], r["reason"]) for r in s["rounds"]] == \
        [(r["kept"], r["reason"]) for r in ref["rounds"]]


def ref_calls():
    return [(0, "evaluate")] + [(r, st) for r in (1, 2) for st in ("collect", "export", "train", "evaluate")]


def test_kill_between_stages_resumes_at_the_next_stage(setup):
    tmp, raw = setup
    f = Fakes(SUCCESS)
    # a kill right after round 1's train finished: its manifest says done, evaluate never started
    orig = f.evaluate

    def killed_before_evaluate(loop, rnd, ctx):
        if rnd == 1 and not getattr(killed_before_evaluate, "done", False):
            killed_before_evaluate.done = True
            raise Kill()
        return orig(loop, rnd, ctx)
    f.evaluate = killed_before_evaluate
    with pytest.raises(Kill):
        run(tmp, raw, f)
    n_train = len(f.called("train"))
    run(tmp, raw, f)
    assert len(f.called("train")) == n_train + 1        # only round 2's train ran after the resume
    assert f.called("collect") == [(1, "collect"), (2, "collect")]


def test_changed_input_reruns_that_stage_from_scratch_and_what_follows(setup):
    tmp, raw = setup
    f = Fakes(SUCCESS)
    run(tmp, raw, f)
    (tmp / "out" / "round_01" / "train" / "stale").write_text("x")
    raw["train"]["overrides"]["steps"] = 4
    f.calls.clear()
    run(tmp, raw, f)
    # collection and export are unchanged; both trains rerun (new config), and the evaluations of new models
    assert f.called("collect") == [] and f.called("export") == []
    assert f.called("train") == [(1, "train"), (2, "train")]
    assert all(resume is False for _, s, resume in f.calls if s == "train")
    assert not (tmp / "out" / "round_01" / "train" / "stale").exists()      # a fresh work directory


def test_missing_output_file_reruns_the_stage(setup):
    tmp, raw = setup
    f = Fakes(SUCCESS)
    run(tmp, raw, f)
    os.remove(str(tmp / "out" / "round_02" / "train" / "model.pt"))
    f.calls.clear()
    run(tmp, raw, f)
    assert f.called() == [(2, "train")]      # same model content again: its evaluation is still valid


@pytest.mark.parametrize("via", ["generate", "ros"])
def test_disk_check_refuses_before_collecting(setup, via):
    tmp, raw = setup
    f = Fakes(SUCCESS)
    raw["collect"].update(min_free_gb=2.0, via=via)
    with pytest.raises(Refused) as e:
        run(tmp, raw, f, disk_free=1.5 * 1024 ** 3)
    assert "collect.min_free_gb" in str(e.value) and "1.5 GB free" in str(e.value)
    assert ("bags" if via == "ros" else "generate's bound") in str(e.value)
    assert f.called() == [(0, "evaluate")]


def test_generate_disk_bound_by_hand(setup):
    tmp, raw = setup
    raw["collect"].update(worlds=[{"type": "wall"}, {"type": "empty"}], sim_time_s=100, chunk_s=50)
    _, cfg = make(tmp, raw)
    # 2 worlds x 2 chunks of 50 s: (50 s x 4 Hz + 1) steps x 96 x 128 x 3 B each, plus generate's 64 MiB
    assert L.dataset_bytes_bound(cfg) == 4 * 201 * 36864 + 64 * 1024 ** 2
    # 1 h of one world: 530.8 MB at most, against 960 MB of bags (16 MB per sim minute)
    raw["collect"].update(worlds=[{"type": "wall"}], sim_time_s=3600, chunk_s=300)
    _, cfg = make(tmp, raw)
    assert L.dataset_bytes_bound(cfg) == 12 * 1201 * 36864 + 64 * 1024 ** 2


def test_decide_by_hand():
    ev = lambda k, n=5, err=0: {"methods": {"a": {"n": n, "success": k, "error": err}}}  # noqa: E731
    cur = {"eval": ev(2), "label": "x"}
    assert decide(cur, {"eval": ev(2)}, ["a"], "success")[0]                  # a tie is not worse: kept
    assert not decide(cur, {"eval": ev(1)}, ["a"], "success")[0]
    assert not decide(cur, {"eval": ev(3, err=1)}, ["a"], "success")[0]  # more errors: broken
    assert not decide(cur, {"eval": ev(0, n=0)}, ["a"], "success")[0]


def test_pick_holdout():
    assert pick_holdout(["b", "a"], 0.25) == ["b"]             # max(1, round(0.5)) = 1, the last by name
    assert pick_holdout(["a"], 0.25) == ["a"]
    assert pick_holdout(list("abcdefgh"), 0.25) == ["g", "h"]  # round(2.0)
    assert pick_holdout(["a", "b"], 0.9) == ["b"]               # leaves one to train on


@pytest.mark.parametrize("via", ["generate", "ros"])
def test_collect_plan_chunks_and_seeds(setup, via):
    tmp, raw = setup
    raw["collect"] = {"worlds": [{"type": "wall"}, {"type": "urban", "seed": 3, "detector": "imu"}],
                      "sim_time_s": 700, "chunk_s": 300, "seed": 5, "via": via}
    _, cfg = make(tmp, raw)
    plan = L.collect_plan(cfg, 2)
    # ceil(700 / 300) = 3 chunks of 233.333 s per world; seeds 5 + 1000 * 2 + 0..5
    assert [p["name"] for p in plan] == ["r02_wall_0_c00", "r02_wall_0_c01", "r02_wall_0_c02",
                                         "r02_urban_3_c00", "r02_urban_3_c01", "r02_urban_3_c02"]
    assert [p["seed"] for p in plan] == list(range(2005, 2011))
    assert plan[0]["duration"] == pytest.approx(233.333) and plan[3]["detector"] == "imu"
    assert plan[3]["world_spec"] == {"type": "urban", "seed": 3}
    # rtf is collect_many's (collect.launch's cap); generate runs at machine speed
    assert all(("rtf" in p) == (via == "ros") for p in plan)


def test_generate_plan_is_a_valid_plan_of_the_rounds_chunks(setup):
    """The collect stage's generate plan: every chunk a run named as the chunk, in its world (type +
    world_seed, or the world YAML) with the chunk's own seed, the loop's camera and export settings."""
    from badgr_eval.improve import stages
    from badgr_learning.generate.plan import parse_plan
    from badgr_sim import world as W
    tmp, raw = setup
    W.save(W.generate("empty", 4), str(tmp / "mine.yaml"))
    (tmp / "settings.yaml").write_text("bumpy_threshold_radps: 0.12\nstuck_onset_s: 0.7\n")
    raw["collect"] = {"worlds": [{"type": "wall", "seed": 2, "detector": "imu"}, {"world": "mine.yaml"}],
                      "sim_time_s": 50, "chunk_s": 20, "seed": 7, "camera": "fisheye"}
    raw["export"] = {"settings": "settings.yaml"}
    _, cfg = make(tmp, raw)
    plan = parse_plan(stages.generate_plan(cfg, L.collect_plan(cfg, 1)), "improve plan")
    # 3 chunks of 16.667 s per world, seeds 7 + 1000 + 0..5
    assert [r.name for r in plan.runs] == ["r01_wall_2_c00", "r01_wall_2_c01", "r01_wall_2_c02",
                                           "r01_mine_c00", "r01_mine_c01", "r01_mine_c02"]
    assert [r.seed for r in plan.runs] == list(range(1007, 1013))
    assert {(r.world, r.world_seed, r.detector) for r in plan.runs[:3]} == {("wall", 2, "imu")}
    assert {(r.world_file, r.world_seed, r.detector) for r in plan.runs[3:]} == \
        {(str(tmp / "mine.yaml"), None, "lidar")}
    assert plan.camera == "fisheye" and plan.runs[0].duration_s == pytest.approx(16.667)
    assert plan.export == {"bumpy_threshold_radps": 0.12, "stuck_onset_s": 0.7}


@pytest.mark.parametrize("edit, needle", [
    (lambda r, t: r.update(modle="x"), "modle: unknown key"),
    (lambda r, t: r.update(model="nope/model.pt"), "model: no such file"),
    (lambda r, t: os.remove(str(t / "model" / "model_state.pt")), "model: no model_state.pt beside"),
    (lambda r, t: _set_json(t / "model" / "model.json", horizon=6),
     "model: model.json horizon is 6, the training config has %d" % SHIPPED_H),
    (lambda r, t: (t / "data" / "manifest.json").write_text(json.dumps(
        {"format": "badgr-dataset-manifest", "total_steps": 0, "files": []})), "data: the dataset"),
    (lambda r, t: os.remove(str(t / "data" / "manifest.json")), "data: "),
    (lambda r, t: r["collect"].update(chunk_s=60), "collect.chunk_s: a round must collect at least 2"),
    (lambda r, t: r["collect"].update(via="rosbag"), "collect.via: expected one of generate | ros"),
    (lambda r, t: r["collect"].update(camera="thermal"), "collect.camera: expected one of pinhole | fisheye"),
    (lambda r, t: r["collect"].update(rtf=4), "collect.rtf: only for collect.via ros"),
    (lambda r, t: r["collect"].update(mb_per_sim_min=16), "collect.mb_per_sim_min: only for collect.via ros"),
    (lambda r, t: r["collect"].update(via="ros", chunk_s=20), "collect.chunk_s: must be >= 30 s"),
    (lambda r, t: r["collect"]["worlds"][0].update(detector="sonar"), "collect.worlds[0].detector"),
    (lambda r, t: r["collect"].update(hours=3), "collect.hours: unknown key"),
    (lambda r, t: r["train"]["overrides"].update(stepz=3), "train.overrides: unknown config keys"),
    (lambda r, t: r["train"]["overrides"].update(holdout_bags=["a"]), "train.overrides.holdout_bags"),
    (lambda r, t: r["evaluate"].update(methods=["naive"]), "evaluate.methods: naive has policy naive"),
    (lambda r, t: r.pop("evaluate"), "evaluate: missing"),
    (lambda r, t: r.update(rounds=0), "rounds: must be >= 1"),
])
def test_bad_input_is_one_line_naming_the_key_exit_2(setup, edit, needle, capsys):
    tmp, raw = setup
    edit(raw, tmp)
    import yaml
    p = tmp / "loop.yaml"
    p.write_text(yaml.safe_dump(raw))
    with pytest.raises(LoopError) as e:
        config.load(str(p))
    assert needle in str(e.value) and "\n" not in str(e.value)
    assert improve_main([str(p), "--out", str(tmp / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("badgr_eval improve: error: ") and needle in err[0]


def test_generate_collects_chunks_shorter_than_collect_manys_bound(setup):
    tmp, raw = setup
    raw["collect"].update(sim_time_s=40, chunk_s=20)
    _, cfg = make(tmp, raw)
    assert cfg["collect"]["via"] == "generate" and cfg["collect"]["chunks"] == 2
    raw["collect"].update(via="ros", rtf=4, mb_per_sim_min=16, sim_time_s=60, chunk_s=30)
    _, cfg = make(tmp, raw)
    assert (cfg["collect"]["rtf"], cfg["collect"]["mb_per_sim_min"]) == (4, 16)


def test_command_line_data_overrides_the_yaml(setup, tmp_path, monkeypatch):
    tmp, raw = setup
    shutil.copytree(str(tmp / "data"), str(tmp / "data2"))
    raw["data"] = "no_such_dir"
    import yaml
    p = tmp / "loop.yaml"
    p.write_text(yaml.safe_dump(raw))
    monkeypatch.chdir(str(tmp))
    cfg = config.load(str(p), overrides={"data": "data2", "model": None})
    assert cfg["data"] == str(tmp / "data2")


def test_shipped_example_loop_is_valid_with_a_dataset(setup):
    tmp, _ = setup
    here = os.path.join(HERE, "..", "..", "loops", "offroad.yaml")
    cfg = config.load(here, overrides={"data": str(tmp / "data")})
    assert cfg["collect"]["chunks"] == 4 and cfg["evaluate"]["methods"] == ["badgr"]
    assert (cfg["collect"]["via"], cfg["collect"]["camera"]) == ("generate", "pinhole")
    assert cfg["train_config"]["steps"] == 3000 and cfg["export"]["settings"].endswith("export_settings.yaml")


def test_shipped_one_round_loop_is_the_one_that_ran(setup):
    # results/archive/improve_offroad_round1: 2 x 10 min in 5-min chunks, 2000 steps, 2 runs and 2 episodes
    # at a time
    tmp, _ = setup
    here = os.path.join(HERE, "..", "..", "loops", "offroad_1round.yaml")
    cfg = config.load(here, overrides={"data": str(tmp / "data")})
    assert cfg["rounds"] == 1 and cfg["collect"]["chunks"] == 2 and cfg["collect"]["jobs"] == 2
    assert cfg["train_config"]["steps"] == 2000 and cfg["evaluate"]["jobs"] == 2


def test_failed_tool_is_a_stage_error_naming_the_stage_and_its_log(tmp_path):
    from badgr_eval.improve import stages
    from badgr_eval.improve.errors import StageError
    from badgr_learning.stage_engine import StageContext
    ctx = StageContext("round_01/train", {}, str(tmp_path), False, lambda m: None)
    log = str(tmp_path / "train.log")
    with pytest.raises(StageError) as e:
        stages._run_tool("train", "train", [sys.executable, "-c", "import sys; sys.exit(4)"], log, ctx)
    assert str(e.value) == "train: train exited with status 4 (log: %s)" % log
    (tmp_path / "train.log.pid").write_text("%d\n" % os.getpid())     # this process: alive
    with pytest.raises(StageError, match=r"^train: train is still running .*pid %d" % os.getpid()):
        stages._run_tool("train", "train", [sys.executable, "-c", "pass"], log, ctx)
