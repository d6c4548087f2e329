"""badgr_eval.entries: world, method and detector entries validated once, with the same message in an
experiment and in an improve loop (only the key's prefix differs: worlds[0] / collect.worlds[0])."""
import pytest

from badgr_eval import entries as E
from badgr_eval.schema import ExperimentError
from badgr_sim import world as W


def test_world_names_default_to_type_and_seed_or_the_file_stem(tmp_path):
    assert E.world("w", {"type": "wall"}, ".") == {"name": "wall_0", "source": {"type": "wall", "seed": 0}}
    assert E.world("w", {"type": "urban", "seed": 3, "name": "u"}, ".")["name"] == "u"
    W.save(W.generate("wall", 0), str(tmp_path / "mywall.yaml"))
    e = E.world("w", {"world": "mywall.yaml"}, str(tmp_path))     # relative to base_dir
    assert e == {"name": "mywall", "source": {"world": str(tmp_path / "mywall.yaml")}}


@pytest.mark.parametrize("w, key, what", [
    ({"type": "moon"}, "w.type", "unknown world type 'moon'"),
    ({"type": "wall", "world": "a.yaml"}, "w", "give either type (+ seed) or world"),
    ({"seed": 2}, "w", "not neither"),
    ({"world": "a.yaml", "seed": 2}, "w.seed", "a world YAML carries its own seed"),
    ({"world": "nope.yaml"}, "w.world", "no such file"),
    ({"type": "wall", "seed": -1}, "w.seed", "must be >= 0"),
    ({"type": "wall", "name": "a b"}, "w.name", "use letters, digits"),
    ({"type": "wall", "pairs": []}, "w.pairs", "unknown key"),           # pairs: the experiment's key only
])
def test_bad_world_entry_names_its_key(w, key, what, tmp_path):
    with pytest.raises(ExperimentError) as e:
        E.world("w", w, str(tmp_path))
    assert str(e.value).startswith(key + ": ") and what in str(e.value), str(e.value)


def test_world_names_are_unique_and_each_gives_the_callers_record():
    got = E.worlds("ws", [{"type": "wall"}, {"type": "wall", "seed": 1}], ".",
                   each=lambda where, raw, entry: (where, entry["name"]))
    assert got == [("ws[0]", "wall_0"), ("ws[1]", "wall_1")]
    with pytest.raises(ExperimentError, match=r"^ws\[1\].name: world name 'wall_0' is used twice$"):
        E.worlds("ws", [{"type": "wall"}, {"type": "wall", "seed": 0}], ".")
    with pytest.raises(ExperimentError, match=r"^ws: expected a non-empty list of worlds$"):
        E.worlds("ws", [], ".")


def test_methods(tmp_path, monkeypatch):
    monkeypatch.setenv("SI_MODELS", "/models")
    ms = E.methods("m", [{"policy": "naive"}, {"name": "b", "policy": "badgr", "model": "$SI_MODELS/x.pt",
                                               "planner": {"gamma": 10}, "rtf": 0.5}],
                   str(tmp_path), planner={"gamma": 50.0}, default_rtf=2.0)
    assert ms == [{"name": "naive", "policy": "naive", "model": None, "planner": {}, "rtf": 2.0,
                   "camera": None},
                  {"name": "b", "policy": "badgr", "model": "/models/x.pt", "planner": {"gamma": 10},
                   "rtf": 0.5, "camera": None}]
    assert E.method("m", {"policy": "badgr", "camera": "fisheye"}, ".")["camera"] == "fisheye"
    # planner=None (a loop reading its target experiment): parameter names are not checked
    assert E.method("m", {"policy": "lidar", "planner": {"anything": 1}}, ".")["planner"] == {"anything": 1}
    for bad, key in [({"policy": "teleport"}, "m[0].policy"), ({"policy": "naive", "planner": {"seed": 1}},
                                                               "m[0].planner.seed"),
                     ({"policy": "naive", "model": "$NOPE_NOT_SET/m.pt"}, "m[0].model"),
                     ({"policy": "badgr", "camera": "spherical"}, "m[0].camera")]:
        with pytest.raises(ExperimentError) as e:
            E.methods("m", [bad], ".", planner={"gamma": 50.0})
        assert str(e.value).startswith(key + ": "), str(e.value)
    with pytest.raises(ExperimentError, match=r"^m\[1\].name: method name 'naive' is used twice$"):
        E.methods("m", [{"policy": "naive"}, {"policy": "naive"}], ".")


def test_detector():
    assert [E.detector("d", d) for d in ("lidar", "imu", "both")] == ["lidar", "imu", "both"]
    with pytest.raises(ExperimentError, match=r"^d: expected one of lidar, imu, both, got 'sonar'$"):
        E.detector("d", "sonar")


def test_experiment_and_loop_refuse_a_world_entry_with_the_same_message(tmp_path):
    from badgr_eval import experiment as X
    from badgr_eval.improve import config as C
    from badgr_eval.improve.errors import LoopError
    bad = {"type": "moon"}
    with pytest.raises(ExperimentError) as ex:
        X.validate({"worlds": [dict(bad, pairs=[{"start": [0, 0], "goal": [1, 0]}])],
                    "methods": [{"policy": "naive"}]}, sim={"gps_noise_m": 0.5, "gps_bias_m": 1.0},
                   planner={"rate": 4.0, "goal_radius_m": 2.0})
    with pytest.raises(LoopError) as lp:
        C.collect_section({"worlds": [bad], "sim_time_s": 60, "chunk_s": 30}, str(tmp_path))
    assert str(ex.value).startswith("worlds[0].type: ")
    assert str(lp.value) == "collect." + str(ex.value)
    with pytest.raises(LoopError) as lp:
        C.collect_section({"worlds": [{"type": "wall", "detector": "sonar"}], "sim_time_s": 60,
                           "chunk_s": 30}, str(tmp_path))
    with pytest.raises(ExperimentError) as ex:
        X.validate({"worlds": [], "methods": [], "detector": "sonar"}, sim={}, planner={})
    assert str(lp.value).split(": ", 1)[1] == str(ex.value).split(": ", 1)[1] == \
        "expected one of lidar, imu, both, got 'sonar'"
