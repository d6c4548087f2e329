"""Lockstep episodes of the whole stack (navigate.launch: sim, detectors, planner nodelet): a rerun with the
same seeds reproduces the outcome and the ground-truth path, and a planner that stops answering ends the
episode with an error naming it instead of hanging. Nothing about wall time is asserted; each episode
waits on conditions under the runner's wall guard."""
import json
import math
import os
import shutil
import signal
import subprocess
import threading
import time

import pytest
import yaml

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(shutil.which("roslaunch") is None or not os.environ.get("ROS_PACKAGE_PATH"),
                                 reason="needs the built workspace (source scripts/env.sh)")]

# One short episode of the learned planner per world type, on the first pair of the committed experiments
# (urban.yaml's and offroad.yaml's worlds, seed 101), 15 s of sim time.
REPRO = {"name": "t_lockstep_repro", "lockstep": True, "sim_time_cap_s": 15,
         "worlds": [{"type": "urban", "seed": 101,
                     "pairs": [{"start": [5.5, 1.1, 2.514], "goal": [-11.3, 13.3]}]},
                    {"type": "offroad_dense", "seed": 101,
                     "pairs": [{"start": [-7.3, -6.3, 1.445], "goal": [-4.7, 14.3]}]}],
         "methods": [{"name": "badgr", "policy": "badgr"}]}


def records(d):
    out = {}
    for name in sorted(os.listdir(os.path.join(d, "records"))):
        with open(os.path.join(d, "records", name)) as f:
            out[name] = json.load(f)
    return out


def test_a_lockstep_rerun_reproduces_outcome_and_path(tmp_path):
    from badgr_eval import runner
    path = tmp_path / "repro.yaml"
    path.write_text(yaml.safe_dump(REPRO, sort_keys=False))
    runs = []
    for i in (1, 2):
        recs, _ = runner.run_experiment(str(path), str(tmp_path / ("run%d" % i)), progress=False,
                                        summarize=False)
        assert len(recs) == 2
        runs.append(records(str(tmp_path / ("run%d" % i))))
    assert sorted(runs[0]) == sorted(runs[1])
    for name, a in runs[0].items():
        b = runs[1][name]
        assert a["outcome"] != "error", a["reason"]
        assert a["lockstep"] and a["latency_s"] == 0.05 and a["rtf_achieved"] > 0
        assert (a["outcome"], a["reason"]) == (b["outcome"], b["reason"]), name
        assert a["planning_steps"] == b["planning_steps"] and a["sim_time_s"] == b["sim_time_s"], name
        # the path (points every 0.1 m of driving, 1 cm resolution) point by point: within 1 cm
        assert len(a["path"]) == len(b["path"]) and len(a["path"]) > 10, name
        worst = max(math.hypot(p[0] - q[0], p[1] - q[1]) for p, q in zip(a["path"], b["path"]))
        assert worst <= 0.01 + 1e-9, (name, worst)


def _planner_manager(token):
    """The episode's nodelet manager (it holds the planner nodelet), once it runs."""
    import psutil
    from badgr_eval import procs
    for p in procs.token_processes(token):
        try:
            if "__name:=planner_manager" in p.cmdline():
                return p
        except psutil.NoSuchProcess:
            pass
    return None


def _sim_time(port, ros_home):
    """The episode's /clock [s] (rostopic on its own master), or None while there is none."""
    from badgr_msgs import ports
    env = ports.own_master_env(port, ros_home)
    try:
        out = subprocess.run(["rostopic", "echo", "-n", "1", "/clock"], env=env, capture_output=True,
                             text=True, timeout=10).stdout
    except subprocess.TimeoutExpired:
        return None
    clock = yaml.safe_load(out.split("---")[0]) if "clock" in out else None
    return clock["clock"]["secs"] + 1e-9 * clock["clock"]["nsecs"] if clock else None


def test_a_planner_that_stops_answering_ends_the_lockstep_episode_with_an_error(tmp_path):
    """The planner's process is frozen (SIGSTOP) once the episode runs: the sim waits lockstep_timeout_s
    (3 s of wall time here) for its answer, then ends with a FATAL naming the tick; the required sim's
    death ends the episode, recorded as an error with that line."""
    from badgr_eval import experiment as X
    from badgr_eval import runner
    raw = {"name": "t_lockstep_dead", "lockstep": True, "sim_time_cap_s": 60,
           "worlds": [{"type": "empty", "seed": 0, "pairs": [{"start": [-8, 0, 0], "goal": [9, 0]}]}],
           "methods": [{"name": "naive", "policy": "naive"}]}
    path = tmp_path / "dead.yaml"
    path.write_text(yaml.safe_dump(raw))
    sim = X.sim_settings()
    exp = X.load(str(path), sim=sim)
    out = str(tmp_path / "out")
    files = runner.prepare(exp, out, str(path))
    run = runner.Runner(1)
    (ep,) = X.episodes(exp)
    spec = runner.build_spec(exp, ep, out, files, run.token, sim)
    spec["launch_args"]["lockstep_timeout_s"] = 3.0
    # the rtf cap holds sim time to wall time, so the episode (17 m, about 20 s) outlasts the wait below
    # (each /clock read is a rostopic process): uncapped, the naive policy reached the goal before the
    # planner was frozen on one loaded fresh clone
    spec["rtf"] = 1.0
    result = {}
    worker = threading.Thread(target=lambda: result.update(rec=run.run_one(spec)))
    worker.start()
    frozen = None
    try:
        # wait for the episode's master and planner, then for sim time past 1 s (the planner has answered
        # at least 4 ticks; 17 m to the goal take it about 20 s), then freeze the planner
        while worker.is_alive() and frozen is None:
            manager = _planner_manager(spec["token"])
            cmd = _launch_cmd(spec["work_dir"])
            if manager is not None and cmd:
                port = int(cmd[cmd.index("-p") + 1])
                t = _sim_time(port, os.path.join(spec["work_dir"], "ros_home"))
                if t is not None and t > 1.0:
                    manager.send_signal(signal.SIGSTOP)
                    frozen = manager
                    continue
            time.sleep(0.2)
        worker.join()
    finally:
        if frozen is not None:
            try:
                frozen.send_signal(signal.SIGCONT)
            except Exception:   # noqa: B902 (gone already: ended with its episode)
                pass
        run.cleanup()
    assert frozen is not None, "the planner never ran"
    rec = result["rec"]
    assert rec["outcome"] == "error" and rec["lockstep"] is True, rec
    reason = rec["reason"]
    assert "lockstep: no answer from the planner" in reason and "within 3 s of wall time" in reason, reason
    assert "sim" in reason                           # the process that died: the sim, a required node


def _launch_cmd(work_dir):
    """roslaunch's command line of the episode (launch.log's first '# attempt' line), or None yet."""
    try:
        with open(os.path.join(work_dir, "launch.log")) as f:
            for line in f:
                if line.startswith("# attempt"):
                    return line.split(": ", 1)[1].split()
    except OSError:
        pass
    return None
