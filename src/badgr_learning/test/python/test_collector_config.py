"""config/collector.yaml (loaded by collect.launch) must hold exactly the library's defaults."""
import os

import yaml

from badgr_learning.collector import CollectorConfig, RandomWalkConfig

YAML = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "collector.yaml")


def test_yaml_equals_the_in_class_defaults():
    with open(YAML) as f:
        params = yaml.safe_load(f)
    walk = {k: v for k, v in params.items() if k in RandomWalkConfig.param_names()}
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
