"""pytest plugin of `scripts/test --fast` (make test-fast): marks `slow` the tests listed in SLOW, which
`-m "not slow"` then leaves out. It lists slow tests of packages whose test files carry no mark of their own
yet; a `pytest.mark.slow` in the test file itself is the better home (badgr_eval's slow files have one):
move an entry there when its file is next edited. A listed test that no longer exists gets a warning.
Wall times: one `make test-fast` on the 2-core x86_64 Debian 12 VM, no GPU, at a load average of ~6-7."""
import os
import warnings

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# A file ("path.py") or one test ("path.py::name", every parameter of it), relative to the repository root.
SLOW = {
    "src/badgr_drivers/test/python/test_badgr_drivers_profiles.py":
        "a roslaunch process per test (--dump-params / --nodes), 40 s for 5 tests",
    "src/badgr_learning/test/python/test_learning_train.py::test_ddp_two_gloo_processes":
        "two training processes, 78 s",
    "src/badgr_learning/test/python/test_learning_train.py::test_short_run_writes_everything_and_resumes":
        "a training run and its resume, 29 s",
    "src/badgr_learning/test/python/test_learning_train.py::test_keep_best_exports_the_lowest_holdout_loss":
        "a training run, 28 s",
    "src/badgr_learning/test/python/test_learning_model.py::test_overfits_tiny_dataset":
        "80 full-batch Adam steps, 34 s",
    "src/badgr_sim/test/python/test_sim_urban_buildings.py::test_no_building_on_a_paved_path":
        "generates 300 urban worlds, 73 s",
    "src/badgr_sim/test/python/test_sim_turning_bumpiness.py":
        "drives the simulator for every command and seed, 28 s",
}


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: starts a ROS master or runs the simulator or a training for "
                                       "long; `make test-fast` (scripts/test --fast) leaves it out")


def pytest_collection_modifyitems(config, items):
    found = set()
    for item in items:
        path = os.path.relpath(str(item.path), ROOT).replace(os.sep, "/")
        for key in (path, "%s::%s" % (path, getattr(item, "originalname", item.name))):
            if key in SLOW:
                item.add_marker(pytest.mark.slow)
                found.add(key)
    for key in sorted(set(SLOW) - found):
        warnings.warn(pytest.PytestWarning("scripts/pytest_slow.py: %s is not collected any more: "
                                           "update SLOW" % key))
