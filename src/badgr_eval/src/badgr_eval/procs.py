"""Processes of an episode: ending every process an episode started (its master port comes from
badgr_msgs.ports).

roslaunch starts each node (and the master) in its own session, so killing roslaunch's process group does
not reach them once roslaunch itself is gone. Every process of an episode therefore carries the episode's
token in its environment (BADGR_EVAL_TOKEN, inherited by roslaunch's children) and the final sweep ends the
processes holding that token, by PID.
"""
import os
import signal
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
