"""node_settings: the sim node's private parameters to NodeSettings and its world, without ROS."""
import math

import pytest

from badgr_sim import node_settings as NS
from badgr_sim import world as W


def test_defaults_are_the_nodes():
    s = NS.read({})
    assert (s.world, s.world_seed, s.caller_dir, s.start, s.save_world) == ("urban", 0, "", {}, "")
    assert (s.rtf, s.auto_reset_on_flip, s.publish_ground_truth, s.start_paused) == (1.0, False, True, False)
    assert s.config.camera_width == 160 and s.config.seed == 0


def test_simconfig_fields_by_name_and_world_seed_defaults_to_the_noise_seed():
    # launch-style values: numbers may arrive as strings or ints; `world` is the node's, not SimConfig's
    s = NS.read({"seed": 3, "camera_width": "96", "camera_rate_hz": 5, "world": "wall"})
    assert (s.config.seed, s.config.camera_width, s.config.camera_rate_hz) == (3, 96, 5.0)
    assert s.world == "wall" and s.world_seed == 3          # no world_seed: the noise seed, 3
    assert NS.read({"seed": 3, "world_seed": "7"}).world_seed == 7


def test_start_overrides_take_numbers_and_skip_empty_ones():
    s = NS.read({"start_x": "", "start_y": "1.5", "start_yaw": -0.5})
    assert s.start == {"y": 1.5, "yaw": -0.5}


@pytest.mark.parametrize("params, needle", [
    ({"camera_rate_hz": 0}, "camera_rate_hz = 0 must be in (0, 1/timestep_s = 200]"),   # 1 / 0.005 s
    ({"camera_width": 4}, "camera size 4x120"),
    ({"rtf": -1}, "rtf must be >= 0"),
    ({"rtf": "fast"}, "rtf must be >= 0"),
    ({"start_x": "left"}, "start_x must be a number or empty, got 'left'"),
    ({"world_seed": "one"}, "world_seed must be an integer"),
])
def test_bad_values_are_refused_naming_the_parameter(params, needle):
    with pytest.raises(NS.SettingsError) as e:
        NS.read(params)
    assert needle in str(e.value)


@pytest.mark.parametrize("raw, expected", [(0, 0.0), ("0", 0.0), (2, 2.0), ("0.5", 0.5)])
def test_parse_rtf_accepts_non_negative_numbers(raw, expected):
    assert NS.parse_rtf(raw) == expected


@pytest.mark.parametrize("raw", [None, -0.1, float("nan"), math.inf, "x"])
def test_parse_rtf_refuses_the_rest(raw):
    with pytest.raises(NS.SettingsError):
        NS.parse_rtf(raw)


def test_build_world_applies_the_start_overrides():
    # the generated wall world starts at the origin facing east; start_x -1 moves only x
    w = NS.build_world(NS.read({"world": "wall", "start_x": "-1"}))
    assert w["name"] == "wall"
    assert (w["start"]["x"], w["start"]["y"], w["start"]["yaw"]) == (-1.0, 0.0, 0.0)


def test_build_world_reads_a_relative_file_against_caller_dir(tmp_path):
    world = W.generate("wall", 0)
    world["start"]["x"] = -2.5
    W.save(world, str(tmp_path / "w.yaml"))
    s = NS.read({"world": "w.yaml", "caller_dir": str(tmp_path)})
    assert NS.build_world(s)["start"]["x"] == -2.5


def test_build_world_names_the_missing_file(tmp_path):
    s = NS.read({"world": "nope.yaml", "caller_dir": str(tmp_path)})
    with pytest.raises(NS.SettingsError) as e:
        NS.build_world(s)
    assert "cannot build world 'nope.yaml'" in str(e.value) and str(tmp_path / "nope.yaml") in str(e.value)


def test_save_world_path_is_taken_against_caller_dir(tmp_path):
    assert NS.save_world_path(NS.read({})) == ""
    s = NS.read({"save_world": "out/w.yaml", "caller_dir": str(tmp_path)})
    assert NS.save_world_path(s) == str(tmp_path / "out" / "w.yaml")


def test_lockstep_is_off_by_default_with_the_planners_period():
    s = NS.read({})
    assert (s.lockstep, s.lockstep_period_s, s.latency_s) == (False, 0.25, 0.05)
    assert (s.lockstep_timeout_s, s.lockstep_start_timeout_s) == (10.0, 120.0)
    s = NS.read({"lockstep": True, "lockstep_period_s": "0.1", "latency_s": 0})
    assert (s.lockstep, s.lockstep_period_s, s.latency_s) == (True, 0.1, 0.0)


@pytest.mark.parametrize("params, needle", [
    # the control period is 1 / 100 Hz = 0.01 s: a tick cannot come more often
    ({"lockstep": True, "lockstep_period_s": 0.005}, "lockstep_period_s must be >= the sim's control period"),
    ({"lockstep": True, "latency_s": 1.5}, "latency_s must be in [0, 1]"),
    ({"lockstep": True, "start_paused": True}, "start_paused cannot be used with lockstep"),
    ({"lockstep_timeout_s": 0}, "lockstep_timeout_s must be > 0"),
    ({"latency_s": "soon"}, "latency_s must be a number"),
])
def test_bad_lockstep_values_are_refused(params, needle):
    with pytest.raises(NS.SettingsError) as e:
        NS.read(params)
    assert needle in str(e.value)
