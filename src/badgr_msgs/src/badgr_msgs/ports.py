"""Free TCP ports for private ROS masters (one per episode, collection run or test launch).

The one port helper of the stack. It lives in badgr_msgs because every package that starts its own master
depends on this package and on nothing else in common.
"""
import os
import random
import socket

#: below Linux's ephemeral range (32768-60999), from which nodes take the ports of their own servers
PORT_RANGE = (20000, 32000)


def port_is_free(port):
    """True if nothing listens on the port (loopback) and it can be bound on all interfaces."""
    with socket.socket() as s:
        s.settimeout(0.5)   # a listener with a full backlog does not answer; the bind below still fails
        if s.connect_ex(("127.0.0.1", port)) == 0:
            return False
    with socket.socket() as s:
        try:
            s.bind(("", port))
        except OSError:
            return False
    return True


def free_port(rng=None, tries=200, port_range=PORT_RANGE):
    """A port in ``port_range`` (inclusive) that ``port_is_free``; RuntimeError after ``tries`` draws.

    Random draws rather than the kernel's bind(0): a master must outlive this check, and ports of the
    ephemeral range are handed to the nodes' own servers in the meantime."""
    rng = rng or random.SystemRandom()
    for _ in range(tries):
        port = rng.randint(*port_range)
        if port_is_free(port):
            return port
    raise RuntimeError("no free ROS master port in %d-%d" % tuple(port_range))


def own_master_env(port, ros_home=None, base=None, **extra):
    """The environment of a process that talks to a private master on ``port`` (loopback).

    ``base`` (default ``os.environ``) copied; ROS_MASTER_URI set to the port; ROS_HOME set when given, and a
    ROS_LOG_DIR inherited from outside dropped so that the logs follow ROS_HOME; ``extra`` variables added.
    The one place the stack builds it: episodes, collection runs, benchmarks and test-bag recording."""
    env = dict(os.environ if base is None else base)
    env["ROS_MASTER_URI"] = "http://localhost:%d" % int(port)
    if ros_home is not None:
        env["ROS_HOME"] = ros_home
        env.pop("ROS_LOG_DIR", None)
    env.update({k: str(v) for k, v in extra.items()})
    return env
