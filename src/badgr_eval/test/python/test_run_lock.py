"""Two `badgr_eval run`s in one output directory would run the same episodes in the same work folders, each
deleting the other's (seen: a FileNotFoundError for a spec.json and two runners writing one record); the
second is refused, naming the holder, and the lock goes with the holder's process."""
import os
import subprocess
import sys

import pytest
import yaml

from badgr_eval import experiment as X
from badgr_eval import runner as R

HOLDER = """
import sys
from badgr_eval import runner
lock = runner.hold_run_lock(sys.argv[1], None)
print("held", flush=True)
sys.stdin.read()
"""


def start_holder(out_dir):
    p = subprocess.Popen([sys.executable, "-c", HOLDER, str(out_dir)], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "held"      # waits until the child holds the lock
    return p


def test_a_second_run_in_the_directory_is_refused_with_the_holders_pid(tmp_path):
    p = start_holder(tmp_path)
    try:
        with pytest.raises(X.ExperimentError, match=r"in use by another badgr_eval run \(pid %d" % p.pid):
            R.hold_run_lock(str(tmp_path))
    finally:
        p.stdin.close()
        p.wait(timeout=30)
    R.hold_run_lock(str(tmp_path)).close()       # the holder's end released it


def test_shards_lock_apart_and_a_closed_lock_is_free(tmp_path):
    a = R.hold_run_lock(str(tmp_path), (1, 2))
    b = R.hold_run_lock(str(tmp_path), (2, 2))   # shards hold disjoint episodes
    with pytest.raises(X.ExperimentError, match="run.shard-1-of-2.lock"):
        R.hold_run_lock(str(tmp_path), (1, 2))
    a.close()
    b.close()
    R.hold_run_lock(str(tmp_path), (1, 2)).close()


def test_a_whole_run_and_a_shard_exclude_each_other(tmp_path):
    # a whole run's episodes include every shard's: neither may start while the other runs
    a = R.hold_run_lock(str(tmp_path), (1, 2))
    with pytest.raises(X.ExperimentError, match=r"pid %d, run.shard-1-of-2.lock" % os.getpid()):
        R.hold_run_lock(str(tmp_path))
    a.close()
    whole = R.hold_run_lock(str(tmp_path))
    with pytest.raises(X.ExperimentError, match=r"pid %d, run.lock" % os.getpid()):
        R.hold_run_lock(str(tmp_path), (2, 2))
    whole.close()
    R.hold_run_lock(str(tmp_path), (2, 2)).close()


def test_run_experiment_refuses_before_it_writes_anything(tmp_path):
    exp = {"worlds": [{"type": "empty", "seed": 0, "pairs": [{"start": [0, 0, 0], "goal": [6, 0]}]}],
           "methods": [{"name": "naive", "policy": "naive"}]}
    path = tmp_path / "e.yaml"
    path.write_text(yaml.safe_dump(exp))
    out = tmp_path / "out"
    out.mkdir()
    p = start_holder(out)
    try:
        with pytest.raises(X.ExperimentError, match="in use"):
            R.run_experiment(str(path), str(out), progress=False)
    finally:
        p.stdin.close()
        p.wait(timeout=30)
    assert sorted(x.name for x in out.iterdir()) == ["run.lock"]
