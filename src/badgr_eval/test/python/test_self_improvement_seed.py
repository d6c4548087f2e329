"""scripts/self_improvement's SEED: the initial recipe and the improve loop it runs for SEED > 0 are the
committed ones with that training seed (and absolute paths, so the copies in DIR load), and a bad SEED is
refused before anything runs. Needs the workspace (the script asks rospack for badgr_learning)."""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "self_improvement")
PKG = os.path.normpath(os.path.join(HERE, "..", ".."))


def _run(out, seed):
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    if not shutil.which("rosrun") or subprocess.call(["rospack", "find", "badgr_learning"], **quiet) != 0:
        pytest.skip("needs the built workspace (source scripts/env.sh)")
    env = dict(os.environ, SEED=str(seed))
    # an unknown stage: the script derives its files, then refuses the stage before running anything
    return subprocess.run(["bash", SCRIPT, "--out", str(out), "no_such_stage"], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)


def test_seed_1_runs_the_committed_recipe_and_loop_with_training_seed_1(tmp_path):
    from badgr_learning import recipe_config
    from badgr_eval.improve import config as loop_config
    p = _run(tmp_path, 1)
    assert p.returncode == 2 and "unknown stage" in p.stdout, p.stdout
    recipe = recipe_config.load(str(tmp_path / "initial_recipe.yaml"))
    committed = recipe_config.load(os.path.join(PKG, "experiments", "self_improvement",
                                                "initial_recipe.yaml"))
    trains = [st for st in recipe["stages"] if st["kind"] == "train"]
    assert [st["seeds"] for st in trains] == [[1]]
    # everything but the seed is the committed recipe's (the same plan and training configs)
    for st, cst in zip(recipe["stages"], committed["stages"]):
        assert {k: v for k, v in st.items() if k != "seeds"} == {k: v for k, v in cst.items() if k != "seeds"}
    # the loop's model and data are given on the command line (--model, --data)
    (tmp_path / "model.pt").write_text("")
    (tmp_path / "data").mkdir()
    given = {"model": str(tmp_path / "model.pt"), "data": str(tmp_path / "data")}
    loop = loop_config.load(str(tmp_path / "self_improvement.yaml"), False, False, given)
    cloop = loop_config.load(os.path.join(PKG, "loops", "self_improvement.yaml"), False, False, given)
    assert loop["train"]["overrides"] == dict(cloop["train"]["overrides"], seed=1)
    assert loop_config.train_config(loop["train"])["seed"] == 1
    for key in ("collect", "export", "evaluate"):
        assert loop[key] == cloop[key]


def test_a_bad_seed_is_refused(tmp_path):
    p = _run(tmp_path, "one")
    assert p.returncode == 2 and "SEED=one" in p.stdout
    assert not (tmp_path / "initial_recipe.yaml").exists()
