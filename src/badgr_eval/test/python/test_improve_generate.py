"""The improve loop collecting through generate (collect.via generate, the default): the real collect and
export stages on the `wall` test world (2 chunks of 20 s of sim time, generate as a subprocess with the real
detectors), train and evaluate as small fakes. Asserted: the round's files are generate's, named as the
chunks, each chunk its own random-walk seed in the one world, labelled with the loop's export settings,
passed through by export (round, steps, collisions, sha256) into the holdout and the report; a rerun
skips every stage; a deleted file is regenerated alone, byte for byte, and nothing after it reruns."""
import json
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
LEARNING_SRC = os.path.join(HERE, "..", "..", "..", "badgr_learning", "src")
if LEARNING_SRC not in sys.path:
    sys.path.insert(0, LEARNING_SRC)

pytest.importorskip("mujoco")
pytest.importorskip("badgr_drivers.cores", reason="needs the built workspace (source scripts/env.sh)")

from badgr_learning.stage_engine import file_ref  # noqa: E402

SETTINGS = "bumpy_threshold_radps: 0.12\n"


class FakeTrainEvaluate:
    """train writes a model file; evaluate: 1/2 for the starting model, 2/2 for round 1's."""

    def __init__(self):
        self.train_inputs = None

    def train(self, loop, rnd, ctx):
        self.train_inputs = ctx.inputs
        p = os.path.join(ctx.work_dir, "model.pt")
        with open(p, "w") as f:
            f.write("model of round %d" % rnd)
        return {"model": file_ref(p), "metrics": {}}

    def evaluate(self, loop, rnd, ctx):
        k = 1 if ctx.inputs["model"]["path"].endswith("start.pt") else 2
        return {"methods": {"badgr": {"n": 2, "success": k, "success_gt": k, "error": 0}}}


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    import yaml
    from badgr_eval.improve import config, loop as L
    root = tmp_path_factory.mktemp("improve_generate")
    (root / "start.pt").write_text("x")
    (root / "data").mkdir()     # the starting dataset: none here (the fake train reads nothing)
    (root / "data" / "manifest.json").write_text('{"format": "badgr-dataset-manifest", "files": []}')
    (root / "settings.yaml").write_text(SETTINGS)
    (root / "exp.yaml").write_text("name: t\nworlds: []\nmethods:\n  - {name: badgr, policy: badgr}\n")
    raw = {"model": "start.pt", "data": "data", "rounds": 1,
           "collect": {"worlds": [{"type": "wall", "seed": 0, "detector": "lidar"}], "sim_time_s": 40,
                       "chunk_s": 20, "min_free_gb": 0},
           "export": {"settings": "settings.yaml"}, "train": {}, "evaluate": {"experiment": "exp.yaml"}}
    (root / "loop.yaml").write_text(yaml.safe_dump(raw))
    cfg = config.load(str(root / "loop.yaml"), check_model=False, check_data=False)
    fakes = FakeTrainEvaluate()
    logs = []

    def make_loop():
        return L.Loop(cfg, str(root / "out"), stages={"train": fakes.train, "evaluate": fakes.evaluate},
                      log=logs.append)
    lp = make_loop()
    summary = lp.run()
    return {"root": root, "out": root / "out", "loop": lp, "summary": summary, "fakes": fakes,
            "make_loop": make_loop, "logs": logs}


def test_collect_writes_generates_files_into_the_dataset(ran):
    import h5py
    out, lp = ran["out"], ran["loop"]
    col = lp.runner.manifest("round_01/collect")
    assert col["status"] == "done" and col["inputs"]["via"] == "generate"
    names = ["r01_wall_0_c00.h5", "r01_wall_0_c01.h5"]
    assert [os.path.basename(f["path"]) for f in col["outputs"]["files"]] == names
    assert col["outputs"]["sim_time_s"] == 40.0
    # no bags anywhere: the round's collect folder holds the plan and generate's log only
    assert sorted(os.listdir(str(out / "round_01" / "collect"))) == ["generate.log", "plan.yaml"]
    assert sorted(os.listdir(str(out / "dataset"))) == ["manifest.json"] + names
    from badgr_learning.settings import load_settings
    settings_sha = load_settings(str(ran["root"] / "settings.yaml"))[0].digest()
    specs = []
    for n in names:
        with h5py.File(str(out / "dataset" / n), "r") as f:
            spec = json.loads(f.attrs["generate"])
            assert f["stamp"].shape[0] > 0
            assert f.attrs["settings_sha256"] == settings_sha
        specs.append(spec)
    # one world (wall seed 0), each chunk its own random-walk / noise seed: collect.seed + 1000 x 1 + k
    assert [(s["run"]["world"], s["run"]["world_seed"], s["run"]["seed"]) for s in specs] == \
        [("wall", 0, 1000), ("wall", 0, 1001)]
    assert all(s["export"] == {"bumpy_threshold_radps": 0.12} and s["run"]["duration_s"] == 20.0
               for s in specs)


def test_export_passes_the_files_through_to_holdout_train_and_report(ran):
    lp, fakes, s = ran["loop"], ran["fakes"], ran["summary"]
    man = json.load(open(str(ran["out"] / "dataset" / "manifest.json")))
    entries = {e["file"]: e for e in man["files"]}
    files = lp.runner.manifest("round_01/export")["outputs"]["files"]
    assert [f["file"] for f in files] == ["r01_wall_0_c00.h5", "r01_wall_0_c01.h5"]
    for f in files:
        e = entries[f["file"]]
        keys = ("steps", "source_sha256", "settings_sha256", "sha256")
        assert (f["round"], f["collisions"]) + tuple(f[k] for k in keys) == \
            (1, e["stats"]["collisions"]) + tuple(e[k] for k in keys)
    # the holdout is the round's last file; training gets both new files (the starting dataset has none)
    assert fakes.train_inputs["config"]["holdout_bags"] == ["r01_wall_0_c01"]
    assert [lf["file"] for lf in fakes.train_inputs["loop_files"]] == [f["file"] for f in files]
    (r,) = s["rounds"]
    assert r["data_added"]["generated_runs"] == 2 and r["data_added"]["sim_time_s"] == 40.0
    assert r["data_added"]["steps"] == sum(f["steps"] for f in files)
    assert r["data_added"]["holdout_files"] == ["r01_wall_0_c01.h5"] and r["kept"]


def test_rerun_skips_every_stage_and_a_lost_file_is_regenerated_alone(ran):
    lp = ran["make_loop"]()
    lp.run()
    assert lp.runner.ran == [] and len(lp.runner.skipped) == 6
    ds = ran["out"] / "dataset"
    before = json.load(open(str(ds / "manifest.json")))
    os.remove(str(ds / "r01_wall_0_c01.h5"))
    lp = ran["make_loop"]()
    lp.run()
    # collect runs again (an output file is missing), generate writes only the lost run, the same bytes:
    # export's inputs are unchanged and every later stage is skipped
    assert lp.runner.ran == ["round_01/collect"]
    log = (ran["out"] / "round_01" / "collect" / "generate.log").read_text()
    assert "generate: 1 generated, 1 skipped" in log
    assert json.load(open(str(ds / "manifest.json")))["files"] == before["files"]


def test_check_lists_the_stages_and_where_collection_goes(ran, capsys):
    from badgr_eval import cli
    import yaml
    # --check checks the model: the shipped one (H 12) stands in for the fakes' start.pt
    raw = yaml.safe_load((ran["root"] / "loop.yaml").read_text())
    raw["model"] = os.path.join(HERE, "..", "..", "..", "badgr_planner", "models", "default", "model.pt")
    raw["train"] = {"overrides": {"horizon": 12}}
    files = ran["loop"].runner.manifest("round_01/collect")["outputs"]["files"]
    raw["data"] = os.path.dirname(files[0]["path"])     # the round's own labelled files as the start data
    (ran["root"] / "exp_check.yaml").write_text(
        "name: t\nruns: 1\nworlds:\n  - {type: wall, seed: 0, pairs: [{start: [0, 0, 0], goal: [5, 0]}]}\n"
        "methods:\n  - {name: badgr, policy: badgr}\n")
    raw["evaluate"] = {"experiment": "exp_check.yaml"}
    (ran["root"] / "loop_check.yaml").write_text(yaml.safe_dump(raw))
    capsys.readouterr()
    assert cli.improve_main([str(ran["root"] / "loop_check.yaml"), "--out", str(ran["out"]), "--check"]) == 0
    out, err = capsys.readouterr()
    assert [ln.split() for ln in out.splitlines() if ln.startswith("round_01/collect")] == \
        [["round_01/collect", "done"]]
    assert ("collected through generate (camera pinhole) into %s"
            % os.path.join(str(ran["out"]), "round_NN", "collect")) in err, err
