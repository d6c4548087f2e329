"""scripts/general_model's ship stage: the method rank chose is mapped to its model folder through the
validation experiment's own method list (val_general.yaml, ${BADGR_GENERAL_RUN} expanded), and exactly that
folder's files go into models/general with the data table; nothing is shipped when rank keeps the shipped
model; stages refuse to run before the one they need. Run on a copy of the script in a scratch tree, with
`rosrun` and `rospack` stubbed."""
import json
import os
import shutil
import stat
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
VAL = os.path.join(HERE, "..", "..", "experiments", "candidates", "val_general.yaml")

# `rosrun badgr_learning dataset_table DATA --by-type --config X`: prints a table naming its data folder;
# `rosrun badgr_eval clearance --model M --json J`: writes J, and a last line whose AUC is the length of M
FAKE_ROSRUN = """#!/usr/bin/env bash
case "$2" in
  dataset_table) echo "| table of $3 |";;
  clearance) echo "[]" > "$6"; echo "table"
    echo '{"overall": {"auc": '"${#4}"', "p_touching": 0.5, "p_free": null, "touching": 14, "arcs": 30}}';;
  *) echo "unexpected rosrun $*" >&2; exit 3;;
esac
"""


def _exe(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def tree(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "scripts").mkdir(parents=True)
    for f in ("general_model", "publish_results.sh"):
        shutil.copy(os.path.join(SCRIPTS, f), str(pkg / "scripts" / f))
    (pkg / "experiments" / "candidates").mkdir(parents=True)
    shutil.copy(VAL, str(pkg / "experiments" / "candidates" / "val_general.yaml"))
    (tmp_path / "planner" / "models" / "general").mkdir(parents=True)
    (tmp_path / "bin").mkdir()
    _exe(tmp_path / "bin" / "rosrun", FAKE_ROSRUN)
    _exe(tmp_path / "bin" / "rospack", '#!/usr/bin/env bash\necho "%s/${2#badgr_}"\n' % tmp_path)
    out = tmp_path / "out"
    for sub in ("train/seed_0", "train/seed_1", "train/seed_2", "ensemble", "ensemble_caution"):
        d = out / sub
        d.mkdir(parents=True)
        (d / "model.pt").write_text("weights of " + sub)
        (d / "model.json").write_text('{"of": "%s"}' % sub)
    (out / "ensemble" / "member_metrics.json").write_text("{}")
    (out / "select").mkdir()
    for st in ("urban", "offroad", "data"):
        (out / st).mkdir()
        (out / st / "manifest.json").write_text('{"files": [], "of": "%s"}' % st)
    (out / "recipe.json").write_text(json.dumps({"stages": [
        {"stage": "urban", "kind": "generate"}, {"stage": "offroad", "kind": "generate"},
        {"stage": "data", "kind": "merge"}, {"stage": "train", "kind": "train"}],
        "model": {"dir": str(out / "model")}}))
    return tmp_path


def run(tree, *args, env=None):
    env = dict(os.environ, PATH="%s:%s" % (tree / "bin", os.environ["PATH"]), **(env or {}))
    return subprocess.run([str(tree / "pkg" / "scripts" / "general_model")] + list(args), env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)


def _ranked(tree, chosen):
    (tree / "out" / "select" / "rank.json").write_text(json.dumps({"reference": "badgr", "chosen": chosen}))


@pytest.mark.parametrize("chosen, folder", [("general_s1", "train/seed_1"), ("general_ensemble", "ensemble")])
def test_ship_copies_the_chosen_candidates_folder(tree, chosen, folder):
    _ranked(tree, chosen)
    p = run(tree, "--out", str(tree / "out"), "ship")
    assert p.returncode == 0, p.stdout
    dst = tree / "planner" / "models" / "general"
    assert (dst / "model.pt").read_text() == "weights of " + folder
    assert json.loads((dst / "model.json").read_text()) == {"of": folder}
    assert (dst / "member_metrics.json").exists() == (folder == "ensemble")
    assert (dst / "data_table.md").read_text().strip() == "| table of %s |" % (tree / "out" / "data")


def test_ship_leaves_models_general_alone_when_rank_keeps_the_shipped_model(tree):
    _ranked(tree, "badgr")
    p = run(tree, "--out", str(tree / "out"), "ship")
    assert p.returncode == 0 and "rank keeps the shipped model" in p.stdout, p.stdout
    assert os.listdir(str(tree / "planner" / "models" / "general")) == []


def test_keep_copies_the_seeds_manifests_and_recipe_without_machine_paths(tree):
    p = run(tree, "--out", str(tree / "out"), "keep")
    assert p.returncode == 0, p.stdout
    kept = tree / "planner" / "models" / "general" / "run"
    for k in range(3):
        assert (kept / "seeds" / ("seed_%d" % k) / "model.pt").read_text() == "weights of train/seed_%d" % k
    # the generate stages' manifests, not the merge's
    assert sorted(os.listdir(str(kept / "manifests"))) == ["offroad.manifest.json", "urban.manifest.json"]
    assert json.loads((kept / "manifests" / "urban.manifest.json").read_text())["of"] == "urban"
    assert json.loads((kept / "recipe.json").read_text())["model"]["dir"] == "BADGR_GENERAL_RUN/model"
    assert run(tree, "--out", str(tree / "out"), "keep").returncode == 0      # again: replaced, not nested
    assert sorted(os.listdir(str(kept))) == ["manifests", "recipe.json", "seeds"]


def test_stages_refuse_without_the_stage_before_and_unknown_stages(tree):
    p = run(tree, "--out", str(tree / "out"), "ship")                     # no rank.json yet
    assert p.returncode == 2 and "general_model: %s/select/rank.json is missing: run stage select first" % (
        tree / "out") in p.stdout
    (tree / "out" / "recipe.json").unlink()
    for stage in ("keep", "select"):                                      # no recipe.json
        p = run(tree, "--out", str(tree / "out"), stage)
        assert p.returncode == 2 and "recipe.json is missing: run stage recipe first" in p.stdout
    p = run(tree, "--out", str(tree / "out"), "select")
    assert p.returncode == 2 and "recipe.json is missing: run stage recipe first" in p.stdout
    p = run(tree, "--out", str(tree / "out"), "train")
    assert p.returncode == 2 and "unknown stage train (recipe keep select clearance ship check)" in p.stdout
    p = run(tree)                                                         # usage: the header, uncommented
    assert p.returncode == 2 and "general_model --out DIR [STAGE...]" in p.stdout, p.stdout
    assert "set -euo pipefail" not in p.stdout and not p.stdout.startswith("#")


# PYTEST for the check stage: reports the model it was given and its arguments, fails when told to
FAKE_PYTEST = """#!/usr/bin/env bash
echo "checked $BADGR_CHECK_MODEL with $* in $(basename "$PWD")"
exit "${FAKE_PYTEST_RC:-0}"
"""


@pytest.mark.parametrize("rc", [0, 1])
def test_check_runs_the_model_checks_on_the_shipped_model_and_keeps_their_report(tree, rc):
    (tree / "pkg" / "test" / "python").mkdir(parents=True)
    _exe(tree / "bin" / "fake_pytest", FAKE_PYTEST)
    general = tree / "planner" / "models" / "general"
    (general / "model.pt").write_text("weights")
    env = {"PYTEST": str(tree / "bin" / "fake_pytest"), "FAKE_PYTEST_RC": str(rc)}
    p = run(tree, "--out", str(tree / "out"), "check", env=env)
    assert p.returncode == rc, p.stdout
    assert ("passes the model checks" in p.stdout) == (rc == 0)
    assert ("fails a model check" in p.stdout) == bool(rc)
    # the report without machine paths: the checkout (here the scratch tree's parent) reads REPO
    report = (general / "model_checks.txt").read_text()
    assert report.strip() == ("checked REPO/%s/planner/models/general/model.pt with -q -p no:cacheprovider "
                              "test_model_checks.py in python" % tree.name)


def test_check_has_nothing_to_check_when_nothing_was_shipped(tree):
    p = run(tree, "--out", str(tree / "out"), "check")
    assert p.returncode == 0 and "nothing to check" in p.stdout, p.stdout
    assert not (tree / "planner" / "models" / "general" / "model_checks.txt").exists()


def test_clearance_tables_every_candidate_that_exists_and_the_shipped_model(tree):
    _ranked(tree, "badgr")
    (tree / "out" / "ensemble_caution" / "model.pt").unlink()                # a candidate not built
    shipped = tree / "planner" / "models" / "default"
    shipped.mkdir(parents=True)
    (shipped / "model.pt").write_text("shipped")
    p = run(tree, "--out", str(tree / "out"), "clearance")
    assert p.returncode == 0 and "clearance: 5 models" in p.stdout, p.stdout
    assert "general_ensemble_caution: no" in p.stdout
    table = (tree / "out" / "select" / "clearance.md").read_text().splitlines()
    rows = {line.split(" | ")[0].lstrip("| "): line for line in table[2:]}
    assert sorted(rows) == ["badgr", "general_ensemble", "general_s0", "general_s1", "general_s2"]
    assert rows["badgr"] == "| badgr | %.2f | 0.50 | - | 14 of 30 |" % len(str(shipped / "model.pt"))
    assert (tree / "out" / "select" / "clearance" / "general_s1.json").read_text().strip() == "[]"
    archived = tree / "pkg" / "experiments" / "results" / "archive" / "val_general" / "clearance.md"
    assert archived.read_text().splitlines() == table


def test_the_turns_recipe_reuses_the_general_recipes_data_and_its_two_fine_tunes_differ_in_data_only():
    # models/general/turns.yaml runs in the general recipe's folder: its first three stages must be the
    # general recipe's own (name, kind, plan, data), so they are skipped as done and not made again (74 h);
    # its candidate and control fine-tune the general model's seed 0 alike, on different data.
    pytest.importorskip("rospkg")
    from badgr_learning import recipe_config as RC
    models = os.path.join(HERE, "..", "..", "..", "badgr_planner", "models", "general")
    try:
        general, turns = (RC.load(os.path.join(models, f)) for f in ("recipe.yaml", "turns.yaml"))
    except RC.RecipeError as e:
        pytest.skip("workspace not sourced (%s)" % e)
    assert turns["stages"][:3] == general["stages"][:3]
    st = {s["name"]: s for s in turns["stages"]}
    cand, ctrl = st["turns"], st["turns_control"]
    assert {k: v for k, v in cand.items() if k not in ("name", "data")} == \
        {k: v for k, v in ctrl.items() if k not in ("name", "data")}
    assert ctrl["data"] == "data" and st[cand["data"]]["data"] == ["data", "turns_urban"]
    assert cand["config"] == [s for s in general["stages"] if s["name"] == "train"][0]["config"]
    assert os.path.isfile(cand["init"]) and cand["init"].endswith("seeds/seed_0/model_state.pt")
