"""config/collector.yaml plus the robot profile (both loaded by collect.launch) hold exactly the library's
defaults; the collector node accepts the profile's keys and uses its topics, `simulated` and IMU mounting."""
import math
import os

import pytest
import yaml

from badgr_learning.collector import CollectorConfig, RandomWalkConfig
from badgr_learning.collector import params as node_params
from badgr_learning.orientation import tilt_of
from badgr_learning.profile import load_profile

HERE = os.path.dirname(os.path.abspath(__file__))
YAML = os.path.join(HERE, "..", "..", "config", "collector.yaml")
LIMITS = ("linear_min_mps", "linear_max_mps", "angular_min_radps", "angular_max_radps")


def _params(profile="sim", **extra):
    with open(YAML) as f:
        params = yaml.safe_load(f)
    params.update(load_profile(profile))
    params.update(extra)
    return params


def test_yaml_and_profile_equal_the_in_class_defaults():
    with open(YAML) as f:
        params = yaml.safe_load(f)
    # The action limits are the robot's: only in the profile, not in collector.yaml.
    assert not set(LIMITS) & set(params)
    profile = load_profile("sim")
    walk = {k: v for k, v in params.items() if k in RandomWalkConfig.param_names()}
    walk.update({k: profile[k] for k in LIMITS})
    machine = {k: v for k, v in params.items() if k not in walk}
    # Every name is known (from_dict raises on an unknown one) and every default is listed.
    assert RandomWalkConfig.from_dict(walk) == RandomWalkConfig().validated()
    assert set(walk) == set(RandomWalkConfig.param_names())
    assert CollectorConfig.from_dict(machine) == CollectorConfig().validated()
    # sim and duration_s come from collect.launch's robot and duration args.
    names = set(CollectorConfig.__dataclass_fields__) - {"sim", "duration_s"}
    assert set(machine) == names


def test_to_dict_round_trip():
    c = RandomWalkConfig.from_dict({"angular_tau_s": 2.5, "linear_std_mps": 0.1})
    assert RandomWalkConfig.from_dict(c.to_dict()) == c


def test_node_reads_the_profile():
    node, walk, machine = node_params.split_params(_params("sim"))
    assert machine.sim and node["simulated"]
    assert node["topics"] == {"cmd_vel": "cmd_vel", "odometry": "odometry/filtered", "imu": "imu/data"}
    assert (walk.linear.lo, walk.linear.hi) == (0.75, 1.25)
    node, walk, machine = node_params.split_params(_params("jackal", robot="jackal"))
    assert not machine.sim  # a flip waits for an operator
    with pytest.raises(ValueError, match="unknown parameter"):
        node_params.split_params(_params("sim", footprint_lenght_m=0.3))
    with pytest.raises(ValueError, match="imu/accel_units"):
        node_params.split_params(_params("sim", imu={"accel_units": "G"}))


def test_flip_check_uses_the_profiles_imu_mounting():
    # An upside-down IMU at rest reads (0, 0, -9.81): raw, a tilt of pi (a flip); through the profile's
    # mounting [pi, 0, 0] it is level. An IMU in g reads (0, 0, 1.0): level once scaled (|a| >= 1 m/s^2).
    from sensor_msgs.msg import Imu
    m = Imu()
    m.linear_acceleration.z = -9.81
    assert tilt_of(m) == pytest.approx(math.pi)
    node, _, _ = node_params.split_params(_params("sim", imu={"mounting_rpy_rad": [math.pi, 0.0, 0.0]}))
    assert tilt_of(m, node["imu_mounting"]) == pytest.approx(0.0, abs=1e-9)
    m.linear_acceleration.z = 0.9
    assert tilt_of(m) is None  # below 1 m/s^2: no direction read
    node, _, _ = node_params.split_params(_params("sim", imu={"accel_units": "g"}))
    assert tilt_of(m, node["imu_mounting"]) == pytest.approx(0.0)


def test_start_gate_entries_are_checked():
    assert node_params.gate_entries([{"node": "/a"}, {"node": "/m", "nodelets": ["/n"]}]) == \
        [{"node": "/a", "nodelets": []}, {"node": "/m", "nodelets": ["/n"]}]
    for bad in ("/recorder", [{"node": "recorder"}], [{"nodes": "/a"}], [{"node": "/m", "nodelets": "/n"}],
                [{"node": "/m", "nodelets": ["n"]}], ["/a"]):
        with pytest.raises(ValueError, match="start_gate"):
            node_params.gate_entries(bad)
    with pytest.raises(ValueError, match="only applies to robot 'sim'"):
        node_params.split_params(_params("jackal", robot="jackal", start_gate=[{"node": "/recorder"}]))
