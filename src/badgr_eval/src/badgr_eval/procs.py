"""Processes of an episode: a verified-free master port, and ending every process an episode started.

roslaunch starts each node (and the master) in its own session, so killing roslaunch's process group does
not reach them once roslaunch itself is gone. Every process of an episode therefore carries the episode's
token in its environment (BADGR_EVAL_TOKEN, inherited by roslaunch's children) and the final sweep ends the
processes holding that token, by PID.
"""
import os
import random
import signal
import socket
import time

import psutil

TOKEN_VAR = "BADGR_EVAL_TOKEN"
PORT_RANGE = (20000, 32000)   # below Linux's ephemeral range (32768-60999) that nodes' own servers use


def port_is_free(port):
    """True if nothing listens on the port and it can be bound (all interfaces)."""
    with socket.socket() as s:
        if s.connect_ex(("127.0.0.1", port)) == 0:
            return False
    with socket.socket() as s:
        try:
            s.bind(("", port))
        except OSError:
            return False
    return True


def free_port(rng=None, tries=200):
    rng = rng or random.SystemRandom()
    for _ in range(tries):
        port = rng.randint(*PORT_RANGE)
        if port_is_free(port):
            return port
    raise RuntimeError("no free ROS master port in %d-%d" % PORT_RANGE)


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
