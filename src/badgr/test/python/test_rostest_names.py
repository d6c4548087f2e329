"""Every rostest of the workspace has its own test name: rostest deletes, then reads, rosunit-<name>.xml in
the package's results folder, so two .test files naming one test (a .test that includes another without
renaming its <test>) overwrite each other's results when catkin runs them side by side (-j), and one of them
fails with 'did not generate test results' or reports the other's result."""
import glob
import os

import pytest

roslaunch = pytest.importorskip("roslaunch")

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")


def _tests():
    from roslaunch.config import load_config_default
    out = []
    for path in sorted(glob.glob(os.path.join(SRC, "*", "test", "**", "*.test"), recursive=True)):
        cfg = load_config_default([path], None, verbose=False)
        pkg = os.path.relpath(path, SRC).split(os.sep)[0]
        out += [(pkg, t.test_name, os.path.relpath(path, SRC)) for t in cfg.tests]
    return out


def test_each_rostest_has_its_own_results_file():
    tests = _tests()
    assert len(tests) >= 10, tests                  # the workspace's rostests were found and parsed
    seen = {}
    for pkg, name, path in tests:
        assert (pkg, name) not in seen, ("%s and %s both name test %r of %s"
                                         % (seen[(pkg, name)], path, name, pkg))
        seen[(pkg, name)] = path
    names = {n for _, n, _ in tests}
    assert {"sim_paved_v_badgr", "sim_paved_v_no_bumpy"} <= names
