"""One episode: a fresh ROS master on a verified-free port, `roslaunch badgr navigate.launch`, a monitor
fed from the ground truth and the planner, a JSON record, and every process ended afterwards.

Run as a worker process, one per episode (rospy allows one node per process and one master per node):

    python -m badgr_eval.episode SPEC.json

SPEC.json is written by badgr_eval.runner (see build_spec there). The worker writes spec["record_path"]
atomically and exits 0 whatever the episode's outcome; a non-zero exit is a bug in the runner.
"""
import atexit
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

from badgr_eval import procs
from badgr_eval import provenance
from badgr_eval.outcome import EpisodeMonitor
from badgr_eval.rtf_guard import RtfGuard
from badgr_eval.stamp_order import GROUND_TRUTH, PLAN, StampOrder
from badgr_learning.fileio import write_json_atomic
from badgr_msgs import ports

# roslaunch's lines for a node that died: "[name-N] process has died [pid P, exit code C, ..." and, for a
# required node, "REQUIRED process [name-N] has died!" followed by "process has died [pid P, exit code C, ..."
DIED_RE = re.compile(r"(?:\[([^\]]+)\] |REQUIRED process \[([^\]]+)\] has died!\s*)"
                     r"process has died \[pid (\d+), exit code (-?\d+)")


class Interrupted(Exception):
    pass


def launch_command(spec, port):
    m = spec["method"]
    cmd = ["roslaunch", "-p", str(port), "badgr", "navigate.launch",
           "world:=%s" % spec["world_file"],
           "noise_seed:=%d" % spec["noise_seed"], "planner_seed:=%d" % spec["planner_seed"],
           "start:=%.4f,%.4f,%.4f" % (spec["start"]["x"], spec["start"]["y"], spec["start"]["yaw"]),
           "goal:=%.9f,%.9f" % tuple(spec["goal_latlon"]),
           "policy:=%s" % m["policy"], "rtf:=%g" % spec["rtf"],
           "detectors:=%s" % ("true" if spec["detectors"] else "false"), "detector:=%s" % spec["detector"],
           "output:=log"]
    if spec.get("lockstep"):
        # the sim waits for the planner every period; rtf:=0 above (the experiment's in lockstep)
        cmd += ["lockstep:=true", "latency_s:=%g" % spec["latency_s"]]
    if m.get("model"):
        cmd.append("model:=%s" % m["model"])
    for k, v in sorted(spec.get("launch_args", {}).items()):
        cmd.append("%s:=%s" % (k, v))
    if spec.get("override_file"):
        cmd.append("planner_override:=%s" % spec["override_file"])
    return cmd


class Episode:
    def __init__(self, spec):
        self.spec = spec
        self.rtf_guard = None
        self.token = spec["token"]
        self.work = spec["work_dir"]
        self.ros_home = os.path.join(self.work, "ros_home")
        self.launch_log = os.path.join(self.work, "launch.log")
        self.launch = None
        self.cmd = None
        self.lock = threading.Lock()
        self.errors = []            # planner / sim ERROR and FATAL lines from /rosout
        self.stopped = False
        # wall time [s, monotonic] when the monitor's episode started (first plan) and ended (an outcome):
        # rtf_achieved = the episode's sim time over the wall time between them
        self.wall_start = self.wall_end = None
        # what ended the episode if a process did: {"died": [(name, pid, code), ...]} or {"launch_exited":
        # True}; the record's reason is built from it once every process has ended (failure_reason_final)
        self.death = None
        self.mon = EpisodeMonitor(
            (spec["goal"]["x"], spec["goal"]["y"]), goal_radius_m=spec["goal_radius_m"],
            gps_allowance_m=spec["gps_allowance_m"], sim_time_cap_s=spec["sim_time_cap_s"],
            trapped_window_s=spec["trapped_window_s"], trapped_distance_m=spec["trapped_distance_m"],
            stale_error_s=spec["stale_error_s"])

    # ---------------------------------------------------------------------------------------- launching
    def _start(self):
        """roslaunch on a port verified free before and owned by this episode's master after."""
        os.makedirs(self.ros_home, exist_ok=True)
        import rosgraph
        last = "no port tried"
        for attempt in range(5):
            port = ports.free_port()
            env = ports.own_master_env(port, self.ros_home, PYTHONUNBUFFERED="1",
                                       **{procs.TOKEN_VAR: self.token})
            self.cmd = launch_command(self.spec, port)
            log = open(self.launch_log, "a")
            log.write("# attempt %d: %s\n" % (attempt, " ".join(self.cmd)))
            log.flush()
            self.launch = subprocess.Popen(self.cmd, env=env, stdout=log, stderr=subprocess.STDOUT,
                                           stdin=subprocess.DEVNULL, start_new_session=True)
            log.close()
            os.environ.update({"ROS_MASTER_URI": env["ROS_MASTER_URI"], "ROS_HOME": self.ros_home})
            master = rosgraph.Master("/badgr_eval_probe", master_uri=env["ROS_MASTER_URI"])
            deadline = time.monotonic() + 60.0
            pid = None
            while time.monotonic() < deadline and self.launch.poll() is None:
                try:
                    pid = master.getPid()
                    break
                except Exception:   # noqa: B902 (master not up yet: socket errors of several kinds)
                    time.sleep(0.2)
            if pid is not None:
                import psutil
                try:
                    ours = procs.has_token(psutil.Process(pid), self.token)
                except psutil.NoSuchProcess:
                    ours = False
                if ours:
                    return port
                last = "port %d answered with a master (pid %d) of another process" % (port, pid)
            else:
                last = ("roslaunch exited (code %s) before its master answered" % self.launch.poll()
                        if self.launch.poll() is not None else "master not up after 60 s")
            procs.stop_launch(self.launch, self.token)
            self.launch = None
            if "another process" not in last:
                break
        raise RuntimeError("launch failed: %s (see %s)" % (last, self.launch_log))

    # ------------------------------------------------------------------------------------- diagnostics
    def _died(self):
        try:
            with open(self.launch_log) as f:
                text = f.read()
        except OSError:
            return []
        return [(a or b, pid, code) for a, b, pid, code in DIED_RE.findall(text)]

    def _failure_reason(self, died=None, exit_code=True):
        code = self.launch.poll() if exit_code else None
        parts = ["launch exited (code %s)" % code] if code is not None else []
        died = died or self._died()
        if died:
            parts.append("process died: " + ", ".join("%s (exit %s)" % (n, c) for n, _, c in died))
        # the cause is usually the first FATAL (else ERROR) line; what failed after it comes later. The
        # nodelet loader's "Failed to load nodelet" is a consequence: the manager's own line says why.
        errs = list(self.errors) + self._log_errors()
        fatal = [e for e in errs if e.startswith("FATAL")]
        first = next((e for e in fatal if "Failed to load nodelet" not in e),
                     fatal[0] if fatal else (errs[0] if errs else None))
        if first:
            parts.append("first error: " + first)
        if errs and errs[-1] != first and not errs[-1].endswith(first.split(": ", 1)[-1]):
            parts.append("last error: " + errs[-1])
        return "; ".join(parts)

    def failure_reason_final(self):
        """The reason of an episode a process death ended, from the logs once every process has ended (stop():
        a node's log is complete only at its exit, and on a loaded machine the line that names the cause
        comes after the death is seen); None if no death ended it."""
        if self.death is None:
            return None
        if self.death.get("launch_exited"):
            return self._failure_reason()
        return self._failure_reason(self.death["died"], exit_code=False)

    def _log_errors(self):
        """'FATAL ...' / 'ERROR ...' lines of roslaunch's output and the nodes' logs (each file in order)."""
        paths = [self.launch_log]
        for root, _, files in os.walk(os.path.join(self.ros_home, "log")):
            paths += [os.path.join(root, n) for n in sorted(files)
                      if n.endswith(".log") and n != "rosout.log"]
        lines = []
        for path in paths:
            try:
                with open(path, errors="replace") as f:
                    for line in f:
                        line = re.sub(r"\x1b\[[0-9;]*m", "", line).strip()
                        m = re.match(r"^\[ *(ERROR|FATAL)\] \[[0-9.]+(?:, [0-9.]+)?\]: (.*)$", line)
                        if m:
                            lines.append(("%s %s" % (m.group(1), m.group(2)))[:300])
            except OSError:
                pass
        return lines

    # ------------------------------------------------------------------------------------------ running
    def run(self):
        spec = self.spec
        t0 = time.monotonic()
        rtf = spec["rtf"] if spec["rtf"] > 0 else 1.0

        def wall_guard(rtf):
            return spec.get("wall_guard_s") or 60.0 + 4.0 * spec["sim_time_cap_s"] / min(rtf, 1e9)
        guard_s = wall_guard(rtf)
        # rtf 0 (as fast as possible) has no cap to lower; otherwise the cap follows the planner's rate
        target_hz = spec["record"].get("planner_rate_target_hz")
        self.rtf_guard = RtfGuard(spec["rtf"], target_hz) if spec["rtf"] > 0 and target_hz else None
        try:
            self._start()
        except RuntimeError as e:
            self.mon.fail(str(e))
            return self._record(t0, guard_s)
        import rospy
        from badgr_msgs.msg import Bumpiness, Collision, Plan, SimGroundTruth
        from rosgraph_msgs.msg import Log
        rospy.init_node("badgr_eval_episode", anonymous=True, disable_signals=True)
        mon = self.mon

        def gt_in(stamp, m):
            mon.on_ground_truth(stamp, m.pose.position.x, m.pose.position.y, bool(m.in_contact),
                                m.contact_geom, int(m.terrain), bool(m.flipped))

        def plan_in(stamp, m):
            mon.on_plan(stamp if stamp > 0 else mon.t, goal_reached=bool(m.goal_reached),
                        state=int(getattr(m, "state", 0)), stop_reason=getattr(m, "stop_reason", ""),
                        rate_hz=float(getattr(m, "rate_hz", 0.0)), goal_distance_m=m.goal_distance_m)

        feeds = {GROUND_TRUTH: gt_in, PLAN: plan_in,
                 "bumpiness": lambda stamp, m: mon.on_bumpiness(stamp, m.angular_speed_radps),
                 "collision": lambda stamp, m: mon.on_collision_event(stamp, bool(m.collision))}
        # lockstep: in sim-time order whatever thread delivers first (a rerun sees the same sequence)
        order = (StampOrder(lambda stream, stamp, m: feeds[stream](stamp, m)) if spec.get("lockstep")
                 else None)

        def feed(stream, m):
            with self.lock:
                if order:
                    order.add(stream, m.header.stamp.to_sec(), m)
                else:
                    feeds[stream](m.header.stamp.to_sec(), m)
                self._note_wall()

        def plan(m):
            feed(PLAN, m)
            if self.rtf_guard:
                with self.lock:
                    new_rtf = self.rtf_guard.on_plan(m.header.stamp.to_sec(),
                                                     float(getattr(m, "rate_hz", 0.0)))
                if new_rtf is not None:
                    rospy.set_param("/sim/rtf", new_rtf)

        def log(m):
            if not m.msg.startswith(("planner:", "sim:")) and m.level < Log.ERROR:
                return
            with self.lock:
                if m.level >= Log.ERROR:
                    level = "FATAL" if m.level >= Log.FATAL else "ERROR"
                    self.errors.append(("%s %s: %s" % (level, m.name, m.msg))[:300])
                if not order:       # lockstep: Plan.state says it, in order (a log line is out of order)
                    mon.on_log(m.header.stamp.to_sec() or mon.t, m.msg)

        subs = [rospy.Subscriber("sim/ground_truth/state", SimGroundTruth, lambda m: feed(GROUND_TRUTH, m),
                                 queue_size=200),
                rospy.Subscriber("planner/plan", Plan, plan, queue_size=50),
                rospy.Subscriber("events/bumpiness", Bumpiness, lambda m: feed("bumpiness", m),
                                 queue_size=100),
                rospy.Subscriber("events/collision", Collision, lambda m: feed("collision", m),
                                 queue_size=50),
                rospy.Subscriber("/rosout_agg", Log, log, queue_size=200)]
        next_died_check = 0.0
        while True:
            with self.lock:
                if mon.outcome is not None:
                    break
            now = time.monotonic()
            # on a death the reason is provisional here: main() rebuilds it after stop()
            if self.launch.poll() is not None:
                with self.lock:
                    mon.fail(self._failure_reason())
                self.death = {"launch_exited": True}
                break
            if now >= next_died_check:
                died = self._died()
                if died:
                    with self.lock:
                        mon.fail(self._failure_reason(died))
                    self.death = {"died": died}
                    break
                next_died_check = now + 1.0
            if self.rtf_guard:
                guard_s = wall_guard(self.rtf_guard.rtf)
            if now - t0 > guard_s:
                with self.lock:
                    mon.fail("wall-clock guard: %.0f s of wall time passed (%s)" % (
                        guard_s, "no plan from the planner" if mon.t_start is None else
                        "sim time %.1f s of %.0f s" % (mon.sim_time_s(), spec["sim_time_cap_s"])))
                break
            time.sleep(0.05)
        for s in subs:
            s.unregister()
        return self._record(t0, guard_s)

    def _note_wall(self):
        """Marks the wall time of the monitor's start and outcome (under self.lock)."""
        if self.wall_start is None and self.mon.t_start is not None:
            self.wall_start = time.monotonic()
        if self.wall_end is None and self.mon.outcome is not None:
            self.wall_end = time.monotonic()

    def rtf_achieved(self):
        """The episode's sim time over its wall time (first plan to outcome), or None without both."""
        sim_s = self.mon.sim_time_s()
        if self.wall_start is None or self.wall_end is None or not self.wall_end > self.wall_start:
            return None
        return round(sim_s / (self.wall_end - self.wall_start), 2) if sim_s > 0 else None

    def _record(self, t0, guard_s):
        spec = self.spec
        with self.lock:
            result = self.mon.result()
        rec = dict(spec["record"])
        rec.update(result)
        rec["wall_time_s"] = round(time.monotonic() - t0, 1)
        rec["wall_guard_s"] = round(guard_s, 1)
        guard = self.rtf_guard
        # [sim time, new rtf cap, the planner rate that made it] for every time the cap was lowered
        rec["rtf_changes"] = [list(c) for c in guard.changes] if guard else []
        rec["rtf_final"] = guard.rtf if guard else spec["rtf"]
        rec["command"] = " ".join(self.cmd or [])
        rec["lockstep"] = bool(spec.get("lockstep", False))
        rec["latency_s"] = spec.get("latency_s") if rec["lockstep"] else None
        rec["rtf_achieved"] = self.rtf_achieved()
        if rec.get("provenance"):
            # the runner's block (badgr_eval.provenance) dated when this episode ended
            rec["provenance"] = dict(rec["provenance"], date_utc=provenance.utc_now())
        if result["outcome"] == "error":
            rec["logs"] = self.work
        return rec

    def stop(self):
        if self.stopped:
            return
        self.stopped = True
        try:
            import rospy
            if rospy.core.is_initialized():
                rospy.signal_shutdown("episode over")
        except Exception:   # noqa: B902 (best effort: the processes are ended below in any case)
            pass
        procs.stop_launch(self.launch, self.token)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m badgr_eval.episode SPEC.json", file=sys.stderr)
        return 2
    with open(argv[0]) as f:
        spec = json.load(f)
    ep = Episode(spec)
    atexit.register(ep.stop)

    def on_signal(signum, frame):
        raise Interrupted("signal %d" % signum)
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, on_signal)
    try:
        rec = ep.run()
    except Interrupted:
        ep.stop()
        return 130      # no record: a rerun does this episode again
    ep.stop()
    if rec["outcome"] == "error" and ep.death is not None:
        rec["reason"] = ep.failure_reason_final()
    ok = rec["outcome"] != "error"
    write_json_atomic(spec["record_path"], rec)
    if ok and not spec.get("keep_logs"):
        shutil.rmtree(ep.work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
