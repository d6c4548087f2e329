"""The processes badgr_eval starts: ending every process an episode started, and running a tool of the
improve loop (collect_many, train) with its output logged (an episode's master port comes from
badgr_msgs.ports).

roslaunch starts each node (and the master) in its own session, so killing roslaunch's process group does
not reach them once roslaunch itself is gone. Every process of an episode therefore carries the episode's
token in its environment (BADGR_EVAL_TOKEN, inherited by roslaunch's children) and the final sweep ends the
processes holding that token, by PID.

A logged tool runs in its own session; it gets SIGINT when its parent dies, even by kill -9
(PR_SET_PDEATHSIG), and its pid is kept in ``<log>.pid`` while it runs, so a rerun can refuse to start it
beside a copy left by a killed parent.
"""
import os
import signal
import subprocess
import time

import psutil

TOKEN_VAR = "BADGR_EVAL_TOKEN"


def has_token(proc, token, prefix=False):
    try:
        value = proc.environ().get(TOKEN_VAR)
    except (psutil.NoSuchProcess, psutil.AccessDenied, psutil.ZombieProcess, OSError):
        return False
    if value is None:
        return False
    return value.startswith(token) if prefix else value == token


def token_processes(token, prefix=False):
    """Processes (not this one) whose environment carries the token (or a token starting with it)."""
    me = os.getpid()
    out = []
    for p in psutil.process_iter():
        if p.pid != me and has_token(p, token, prefix):
            out.append(p)
    return out


def kill_group(pid, sig):
    try:
        os.killpg(pid, sig)
        return True
    except (ProcessLookupError, PermissionError):
        return False


def sweep(token, prefix=False, grace_s=3.0):
    """SIGTERM every process holding the token, SIGKILL what is left after grace_s; returns the PIDs hit."""
    procs = token_processes(token, prefix)
    for p in procs:
        try:
            p.terminate()
        except psutil.NoSuchProcess:
            pass
    _, alive = psutil.wait_procs(procs, timeout=grace_s)
    for p in alive:
        try:
            p.kill()
        except psutil.NoSuchProcess:
            pass
    psutil.wait_procs(alive, timeout=grace_s)
    return [p.pid for p in procs]


def interrupt_group(popen, sigint_wait_s=25.0):
    """End a process started with start_new_session, as Ctrl-C would: SIGINT to its group (roslaunch stops
    its nodes), SIGKILL to the group if it has not exited after sigint_wait_s."""
    if popen is not None and popen.poll() is None:
        kill_group(popen.pid, signal.SIGINT)
        deadline = time.monotonic() + sigint_wait_s
        while popen.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        if popen.poll() is None:
            kill_group(popen.pid, signal.SIGKILL)
            popen.wait()


def stop_launch(popen, token, sigint_wait_s=25.0):
    """End a roslaunch started with start_new_session (interrupt_group), then sweep whatever still holds
    the token."""
    interrupt_group(popen, sigint_wait_s)
    return sweep(token)


class StillRunning(RuntimeError):
    """A tool of an earlier, killed run is still alive (its pid is in the log's .pid file)."""


def die_with_parent():
    """In the child before exec: SIGINT when the parent process dies, even by kill -9 (Linux prctl
    PR_SET_PDEATHSIG), so a tool is never left running beside a resumed parent; elsewhere a no-op. SIGINT
    is first set back to its default: a loop started in the background by a non-interactive shell (`cmd &`
    in a script) has it ignored, exec keeps an ignored signal ignored, and the tool would then ignore both
    the interrupt and its parent's death."""
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
    except ValueError:   # not the main thread: the disposition stays as inherited
        pass
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGINT), 0, 0, 0)   # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def still_running(pid_path):
    """The pid in pid_path if that process is still alive (a tool of an earlier, killed run), else None."""
    try:
        with open(pid_path) as f:
            pid = int(f.read().split()[0])
        alive = psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
        return pid if alive else None
    except (OSError, ValueError, IndexError, psutil.Error):
        return None


def run_logged(cmd, log_path, log, prefix, echo=True, env=None, name=None):
    """Run a command, its output appended to log_path (and, line by line, to ``log`` after ``prefix``
    when echo); returns its exit status. On an interrupt the child's group gets SIGINT (collect_many and
    train close their files) and is waited for. StillRunning if the tool (``name``, for the message;
    default the command's first argument) of an earlier run is still alive."""
    pid_path = log_path + ".pid"
    old = still_running(pid_path)
    if old:
        raise StillRunning("%s is still running from an earlier run of the loop (pid %d; log %s): wait for "
                           "it to end or stop it (kill -INT %d), then rerun"
                           % (name or os.path.basename(cmd[0]), old, log_path, old))
    with open(log_path, "a") as lf:
        lf.write("$ %s\n" % " ".join(cmd))
        lf.flush()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             env=env, text=True, bufsize=1, start_new_session=True,
                             preexec_fn=die_with_parent)
        with open(pid_path, "w") as f:
            f.write("%d\n" % p.pid)
        try:
            for line in p.stdout:
                lf.write(line)
                lf.flush()
                if echo and line.strip() and "\r" not in line:
                    log("%s%s" % (prefix, line.rstrip()))
            return p.wait()
        except BaseException:
            interrupt_group(p, sigint_wait_s=60.0)
            raise
        finally:
            if p.poll() is not None and os.path.exists(pid_path):
                os.remove(pid_path)
