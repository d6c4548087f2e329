import os
import sys

import pytest
import yaml

# The library (and badgr_sim's, which it uses) importable from the source tree without a built workspace.
HERE = os.path.dirname(os.path.abspath(__file__))
for p in (os.path.join(HERE, "..", "..", "src"), os.path.join(HERE, "..", "..", "..", "badgr_sim", "src")):
    if p not in sys.path:
        sys.path.insert(0, p)


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: starts a ROS master or runs the simulator for long; "
                                       "`make test-fast` (scripts/test --fast) leaves it out")


def one_pair_experiment(name, world, start, goal, method, sim_time_cap_s=40, rtf=4):
    """The YAML text of an experiment with one world (``world`` seed 0), one start/goal pair (start x, y,
    yaw [m, m, rad]; goal x, y [m]) and one method entry: the shape of the episode tests' experiments."""
    return yaml.safe_dump({"name": name, "sim_time_cap_s": sim_time_cap_s, "rtf": rtf,
                           "worlds": [{"type": world, "seed": 0,
                                       "pairs": [{"start": list(start), "goal": list(goal)}]}],
                           "methods": [method]}, sort_keys=False)


@pytest.fixture(scope="session")
def experiment_yaml():
    """one_pair_experiment, for the tests that run real episodes."""
    return one_pair_experiment
