"""The sim camera of an experiment's methods: the model's (model.json camera) unless the experiment sets
one, a mismatch refused before any episode, and the camera named in the launch command and the record."""
import json
import os

import pytest
import yaml

from badgr_eval import experiment as X
from badgr_eval import runner
from badgr_eval.episode import launch_command

HERE = os.path.dirname(os.path.abspath(__file__))
SHIPPED = os.path.join(HERE, "..", "..", "..", "badgr_planner", "models", "default", "model.json")
SIM = {"gps_origin_lat_deg": 37.915021, "gps_origin_lon_deg": -122.334439, "gps_noise_m": 0.5,
       "gps_bias_m": 1.0}
PLANNER = {"rate": 4.0, "goal_radius_m": 2.0, "alpha_bumpy": 1.0, "alpha_pos": 1.0, "gamma": 50.0}


def _model(d, camera=None):
    """A model folder: the shipped model.json, with ``camera`` written in (None: as shipped, none)."""
    os.makedirs(d, exist_ok=True)
    meta = json.load(open(SHIPPED))
    if camera is not None:
        meta["camera"] = camera
    json.dump(meta, open(os.path.join(d, "model.json"), "w"))
    return os.path.join(d, "model.pt")


def _exp(methods):
    worlds = [{"type": "empty", "seed": 0, "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}]
    return X.validate({"worlds": worlds, "methods": methods}, sim=SIM, planner=PLANNER)


def test_the_model_says_which_camera_the_sim_runs(tmp_path):
    fish = _model(str(tmp_path / "fish"), {"model": "fisheye", "fov_deg": 170})
    old = _model(str(tmp_path / "old"))                       # no camera in model.json: pinhole
    exp = _exp([{"name": "bf", "policy": "badgr", "model": fish},
                {"name": "bo", "policy": "badgr", "model": old},
                {"name": "bp", "policy": "badgr", "model": fish, "camera": "fisheye"},
                {"name": "lf", "policy": "lidar", "camera": "fisheye"},
                {"name": "l", "policy": "lidar"},
                {"name": "gone", "policy": "badgr", "model": str(tmp_path / "none" / "model.pt")}])
    assert runner.method_cameras(exp) == {"bf": "fisheye", "bo": "pinhole", "bp": "fisheye", "lf": "fisheye",
                                          "l": "pinhole", "gone": "pinhole"}
    files = runner.prepare(exp, str(tmp_path / "out"))
    for ep in X.episodes(exp):
        spec = runner.build_spec(exp, ep, str(tmp_path / "out"), files, "tok", SIM)
        want = runner.method_cameras(exp)[ep["method"]]
        assert "camera_model:=%s" % want in launch_command(spec, 23456)
        assert spec["record"]["camera"] == want


@pytest.mark.parametrize("explicit, trained", [("pinhole", {"model": "fisheye", "fov_deg": 170}),
                                               ("fisheye", None)])
def test_an_experiment_camera_that_is_not_the_models_is_refused_before_any_episode(tmp_path, explicit,
                                                                                   trained):
    model = _model(str(tmp_path / "m"), trained)
    exp_path = tmp_path / "e.yaml"
    exp_path.write_text(yaml.safe_dump({
        "worlds": [{"type": "empty", "seed": 0, "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}],
        "methods": [{"name": "naive", "policy": "naive"},
                    {"name": "b", "policy": "badgr", "model": model, "camera": explicit}]}))
    other = "fisheye" if explicit == "pinhole" else "pinhole"
    with pytest.raises(X.ExperimentError, match=r"^method b: camera %s, but its model was trained on the %s "
                       r"camera \(.*model.json\)" % (explicit, other)):
        runner.run_experiment(str(exp_path), str(tmp_path / "out"), progress=False, summarize=False)
    assert not os.path.exists(tmp_path / "out")               # nothing prepared, no episode started


def test_a_model_json_with_a_bad_camera_is_an_experiment_error(tmp_path):
    model = _model(str(tmp_path / "m"), {"model": "spherical"})
    with pytest.raises(X.ExperimentError, match=r"^method b: .*model.json: model.json camera: camera model "
                       r"must be one of pinhole, fisheye, got 'spherical'"):
        runner.method_cameras(_exp([{"name": "b", "policy": "badgr", "model": model}]))
