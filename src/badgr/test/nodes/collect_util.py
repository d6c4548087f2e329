"""Helpers of the collect_*.test checkers: run `roslaunch badgr collect.launch` as a user would, on its
own ROS master, and inspect the bags it leaves. (Imported by the checkers, which rostest runs from this
directory.)"""
import atexit
import glob
import os
import signal
import subprocess
import tempfile
import time
import xmlrpc.client

from badgr_msgs.ports import free_port, own_master_env


def _shutting_down():
    try:
        import rospy
        return rospy.is_shutdown()
    except ImportError:
        return False


def wait_for(pred, limit_s, period_s=0.2, what="condition"):
    end = time.monotonic() + limit_s
    while time.monotonic() < end:
        if _shutting_down():
            raise AssertionError("shut down while waiting for %s" % what)
        v = pred()
        if v:
            return v
        time.sleep(period_s)
    raise AssertionError("%s not met within %.0f s" % (what, limit_s))


class CollectLaunch:
    """`roslaunch badgr collect.launch <args>` in a subprocess with its own master and ROS_HOME."""

    def __init__(self, data_dir, **args):
        self.port = free_port()
        self.data_dir = data_dir
        self.ros_home = tempfile.mkdtemp(prefix="collect_test_ros_home_")
        self.env = own_master_env(self.port, ros_home=self.ros_home)
        self.log_path = os.path.join(self.ros_home, "roslaunch.out")
        cmd = ["roslaunch", "-p", str(self.port), "badgr", "collect.launch", "data_dir:=" + data_dir]
        cmd += ["%s:=%s" % (k, v) for k, v in sorted(args.items())]
        self.cmd = cmd
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen(cmd, env=self.env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        # The launch runs in its own session (a Ctrl-C of the checker must not reach it unasked): make sure
        # it never outlives the checker, however the checker ends (rostest time limit: SIGINT, then more).
        atexit.register(self.kill)
        try:
            import rospy
            rospy.on_shutdown(self.kill)
        except ImportError:
            pass

    def kill(self):
        """Stop the launch however the checker ends: roslaunch must take its nodes down itself (they run
        in their own process groups), so SIGINT first, SIGKILL only if it hangs."""
        for sig, wait_s in ((signal.SIGINT, 20.0), (signal.SIGTERM, 10.0), (signal.SIGKILL, None)):
            if self.proc.poll() is not None:
                return
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                return
            if self.wait(wait_s) is not None:
                return

    @property
    def master(self):
        return xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"])

    def node_pid(self, name):
        code, _, uri = self.master.lookupNode("/collect_test", name)
        if code != 1:
            return None
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/collect_test")
        return pid if code == 1 else None

    def call(self, service, *args):
        """`rosservice call` on the launch's master."""
        out = subprocess.run(["rosservice", "call", service] + list(args), env=self.env, timeout=60,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if out.returncode != 0:
            raise AssertionError("rosservice call %s failed: %s" % (service, out.stdout))
        return out.stdout

    def wait(self, timeout_s):
        try:
            return self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return None

    def stop(self, timeout_s=60.0):
        """Ctrl-C the launch (SIGINT to roslaunch), as a user would; kill it if it hangs."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            if self.wait(timeout_s) is None:
                self.kill()
        self.log.close()
        return self.proc.returncode

    def output(self):
        if not self.log.closed:
            self.log.flush()
        with open(self.log_path) as f:
            return f.read()


def bags(data_dir):
    closed = sorted(glob.glob(os.path.join(data_dir, "*.bag")))
    active = sorted(glob.glob(os.path.join(data_dir, "*.bag.active")))
    return closed, active


def split_index(path):
    """Split index N of <name>_N.bag / <name>_N.bag.active."""
    base = os.path.basename(path).split(".bag")[0]
    return int(base.rsplit("_", 1)[1])
