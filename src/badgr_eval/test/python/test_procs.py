"""badgr_eval.procs: a logged tool (the improve loop's collect_many and train) is refused while a copy left
by a killed run is alive, logs its output, and ends when its parent is killed with -9."""
import sys

import pytest

from badgr_eval import procs


def test_tool_of_a_killed_loop_still_running_is_refused_and_a_killed_parent_stops_its_tool(tmp_path):
    import signal
    import subprocess
    import time
    log = str(tmp_path / "tool.log")
    # a stand-in for collect_many left running by a loop killed with -9
    p = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        (tmp_path / "tool.log.pid").write_text("%d\n" % p.pid)
        with pytest.raises(procs.StillRunning) as e:
            procs.run_logged([sys.executable, "-c", "pass"], log, lambda m: None, "", name="collect_many")
        assert "collect_many is still running" in str(e.value) and str(p.pid) in str(e.value)
    finally:
        p.kill()
        p.wait()
    assert procs.run_logged([sys.executable, "-c", "print('hi')"], log, lambda m: None, "") == 0
    assert not (tmp_path / "tool.log.pid").exists() and "hi" in (tmp_path / "tool.log").read_text()
    # kill -9 of the loop's process: its tool gets SIGINT (PR_SET_PDEATHSIG) and ends
    code = ("import sys; sys.path[:0] = %r; from badgr_eval import procs; "
            "procs.run_logged([sys.executable, '-c', 'import time; time.sleep(60)'], %r, print, '')"
            % (sys.path[:3], str(tmp_path / "t2.log")))
    # the parent with SIGINT ignored, as a loop started by `cmd &` in a script has it: its tool must still
    # stop on the parent's death
    parent = subprocess.Popen([sys.executable, "-c", code],
                              preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    pid_file = tmp_path / "t2.log.pid"
    deadline = time.monotonic() + 60
    while not pid_file.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    child = int(pid_file.read_text())
    parent.send_signal(signal.SIGKILL)
    parent.wait()
    import psutil
    deadline = time.monotonic() + 30
    while psutil.pid_exists(child) and psutil.Process(child).status() != psutil.STATUS_ZOMBIE and \
            time.monotonic() < deadline:
        time.sleep(0.05)
    assert procs.still_running(str(pid_file)) is None
