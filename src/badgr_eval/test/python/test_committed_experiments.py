"""Every committed experiment YAML loads (schema, worlds, free starts and goals), so that `make experiments`
and the README's commands cannot fail on a typo; the environment variables their headers name are set the
way their commands set them."""
import glob
import os
import re

import pytest

from badgr_eval import experiment as X

EXP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "experiments")
FILES = sorted(glob.glob(os.path.join(EXP, "*.yaml")) + glob.glob(os.path.join(EXP, "horizon", "*.yaml"))
               + glob.glob(os.path.join(EXP, "candidates", "*.yaml"))
               + glob.glob(os.path.join(EXP, "results", "*", "*.yaml"))
               + glob.glob(os.path.join(EXP, "results", "archive", "*", "*.yaml"))
               + [os.path.join(EXP, "self_improvement", f)
                  for f in ("target.yaml", "target_quick.yaml", "validation.yaml")])


@pytest.mark.parametrize("path", FILES, ids=lambda p: os.path.relpath(p, EXP))
def test_committed_experiment_loads(path, monkeypatch, tmp_path):
    # candidate models are named by environment variables (the commands in each YAML train them)
    with open(path) as f:
        text = f.read()
        for var in set(re.findall(r"\$\{?(BADGR_[A-Z0-9_]+_MODEL)", text)):
            monkeypatch.setenv(var, X.default_model())
        for var in set(re.findall(r"\$\{?(BADGR_[A-Z0-9_]+_RUN)", text)):   # a recipe's output folder
            monkeypatch.setenv(var, str(tmp_path))
    monkeypatch.setenv("SELF_IMPROVEMENT_MODELS", str(tmp_path))
    exp = X.load(path)
    assert exp["worlds"] and exp["methods"]
    for w in exp["worlds"]:
        assert w["pairs"], w


def test_generalisation_uses_no_training_world():
    # the default model's training worlds (models/default/README.md): urban 1-40, offroad 1-6,
    # offroad_dense 1-8, 11-22, offroad_thick 1-18; offroad_forest is in no collection plan
    exp = X.load(os.path.join(EXP, "generalisation.yaml"))
    trained = {"urban": set(range(1, 41)), "offroad": set(range(1, 7)),
               "offroad_dense": set(range(1, 9)) | set(range(11, 23)), "offroad_thick": set(range(1, 19))}
    kinds = set()
    for w in exp["worlds"]:
        src = w["source"]
        kinds.add(src["type"])
        assert src["seed"] not in trained.get(src["type"], set()), src
    assert "offroad_forest" in kinds


def _generate_plan_worlds():
    """(world type, world seed) of every run of every committed generate plan (badgr_learning config/)."""
    from badgr_learning.generate.plan import load_plan
    cfg = os.path.join(X.package_path("badgr_learning"), "config")
    worlds = {}
    for path in sorted(glob.glob(os.path.join(cfg, "generate_*.yaml"))):
        for run in load_plan(path).runs:
            seed = run.world_seed if getattr(run, "world_seed", None) is not None else run.seed
            worlds.setdefault((run.world, seed), os.path.basename(path))
    return worlds


def test_reported_and_validation_worlds_are_in_no_plan_and_in_place_worlds_are(monkeypatch, tmp_path):
    # models are chosen on validation worlds and reported on test worlds that no committed plan collects
    # in; the in-place experiments test where the general model's plans collected (issue #28)
    planned = _generate_plan_worlds()
    assert planned
    paths = [p for p in FILES if "/results/" not in p]
    checked = 0
    for path in paths:
        with open(path) as f:
            text = f.read()
        for var in set(re.findall(r"\$\{?(BADGR_[A-Z0-9_]+_MODEL)", text)):
            monkeypatch.setenv(var, X.default_model())
        for var in set(re.findall(r"\$\{?(BADGR_[A-Z0-9_]+_RUN)", text)):
            monkeypatch.setenv(var, str(tmp_path))
        monkeypatch.setenv("SELF_IMPROVEMENT_MODELS", str(tmp_path))
        exp = X.load(path)
        for w in exp["worlds"]:
            src = w.get("source") or {}
            if "type" not in src or "seed" not in src:
                continue            # a world file of a test world (e.g. paved_v), not a generated type
            key = (src["type"], src["seed"])
            if exp["name"].endswith("_inplace"):
                assert key in planned, (path, key)
            else:
                assert key not in planned, (path, key, planned.get(key))
            checked += 1
    assert checked >= 10
