"""The collector's ROS shell (BADGR Algorithm 1, lines 1-10): `Collector` wires the ROS-free state machine
(badgr_learning.collector) to topics, services and timers; `main` is `rosrun badgr_learning collector`.

Subscribes events/collision, events/bumpiness, odometry/filtered, imu/data; publishes cmd_vel and
collector/status; calls sim/reset after a flip in sim; offers collector/resume for an operator.
Parameters: see the package README ("Collection") and badgr_learning.collector.params; an unknown private
parameter is an error. The robot profile (badgr_drivers/config/robots/<robot>.yaml, loaded into this
namespace by collect.launch) gives the action limits, `simulated`, the topic names (topics/cmd_vel,
topics/odometry, topics/imu) and the IMU mounting and units used by the flip check.
"""
import threading
import time
import xmlrpc.client

import numpy as np
import rosgraph
import rospy
from badgr_msgs.msg import Bumpiness, Collision, CollectorStatus
from badgr_msgs.srv import ResetRobot, ResetRobotRequest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from nodelet.srv import NodeletList
from sensor_msgs.msg import Imu
from std_srvs.srv import SetBool, Trigger, TriggerResponse

from badgr_learning.collector.params import split_params
from badgr_learning.collector.state_machine import CollectorStateMachine, State
from badgr_learning.orientation import tilt_of, yaw_of


class Collector:
    def __init__(self):
        self.node_cfg, walk_cfg, machine_cfg = split_params(rospy.get_param("~", {}))
        seed = self.node_cfg["seed"]
        if seed < 0:
            seed = int(np.random.SeedSequence().entropy % (2 ** 31))
        self.seed = seed
        self.lock = threading.Lock()
        self.machine = CollectorStateMachine(machine_cfg, walk_cfg, rng=seed,
                                             tick_period_s=1.0 / self.node_cfg["rate_hz"])
        topics = self.node_cfg["topics"]
        self.cmd_pub = rospy.Publisher(topics["cmd_vel"], Twist, queue_size=1)
        self.status_pub = rospy.Publisher("collector/status", CollectorStatus, queue_size=10, latch=True)
        self.resume_srv = rospy.Service("collector/resume", Trigger, self._on_resume)
        self.reset_proxy = rospy.ServiceProxy("sim/reset", ResetRobot) if machine_cfg.sim else None
        self.subs = [
            rospy.Subscriber("events/collision", Collision, self._on_collision, queue_size=20),
            rospy.Subscriber("events/bumpiness", Bumpiness, self._on_bumpiness, queue_size=20),
            rospy.Subscriber(topics["odometry"], Odometry, self._on_odom, queue_size=20),
        ]
        if machine_cfg.imu_required:
            self.subs.append(rospy.Subscriber(topics["imu"], Imu, self._on_imu, queue_size=50))
        self.last_log_wall = time.monotonic()
        self.done_wall = None
        self.next_status_t = None
        self.last_state = self.machine.state
        rospy.loginfo("collector: robot=%s seed=%d rate=%.1f Hz walk: v [%.2f, %.2f] m/s std %.3f tau %.2f s,"
                      " w [%.2f, %.2f] rad/s std %.3f tau %.2f s, hold %.2f s; duration %s",
                      self.node_cfg["robot"], seed, self.node_cfg["rate_hz"], walk_cfg.linear.lo,
                      walk_cfg.linear.hi, walk_cfg.linear.std, walk_cfg.linear.tau_s, walk_cfg.angular.lo,
                      walk_cfg.angular.hi, walk_cfg.angular.std, walk_cfg.angular.tau_s, walk_cfg.dt_s,
                      "%.0f s" % machine_cfg.duration_s if machine_cfg.duration_s > 0 else "unlimited")
        rospy.on_shutdown(self._stop_robot)
        if self.node_cfg["start_gate"]:
            threading.Thread(target=self._start_gate, daemon=True).start()
        self.timer = rospy.Timer(rospy.Duration(1.0 / self.node_cfg["rate_hz"]), self._tick)

    # Start gate (sim only). Runs on wall time: the paused simulator publishes no /clock.
    @staticmethod
    def _gate_missing(entries):
        """What the entries' nodes still wait for: nodelets not loaded yet (a nodelet manager lists a
        nodelet once its onInit has returned, so its subscriptions exist), then topics a node subscribes to
        whose publishers are not all connected to it. One system state and one getBusInfo per publisher."""
        missing = []
        for e in entries:
            if e["nodelets"]:
                loaded = set(rospy.ServiceProxy(e["node"] + "/list", NodeletList)().nodelets)
                missing += ["nodelet %s (not loaded in %s yet)" % (n, e["node"])
                            for n in e["nodelets"] if n not in loaded]
        if missing:
            return missing
        master = rosgraph.Master(rospy.get_name())
        pubs, subs, _ = master.getSystemState()
        publishers = dict(pubs)
        links = {}   # publisher -> {(subscriber, topic)} of its connected outbound links
        for gate in (e["node"] for e in entries):
            topics = sorted(t for t, nodes in subs if gate in nodes)
            if not topics:
                missing.append("(%s has no subscriptions yet)" % gate)
            for topic in topics:
                nodes = [n for n in publishers.get(topic, []) if n != gate]
                if not nodes:
                    missing.append("%s (no publisher yet)" % topic)
                for n in nodes:
                    if n not in links:
                        # Slave API getBusInfo of the publisher (rospy and roscpp alike, outbound links):
                        # [id, subscriber caller id, "o", transport, topic, connected, ...]
                        slave = xmlrpc.client.ServerProxy(master.lookupNode(n))
                        _, _, info = slave.getBusInfo(rospy.get_name())
                        links[n] = {(c[1], c[4]) for c in info if c[2] == "o" and c[5]}
                    if (gate, topic) not in links[n]:
                        missing.append("%s from %s to %s" % (topic, n, gate))
        return missing

    def _start_gate(self):
        entries, limit = self.node_cfg["start_gate"], self.node_cfg["start_gate_timeout_s"]
        names = ", ".join(e["node"] for e in entries)
        t0 = time.monotonic()
        missing = ["(not checked)"]
        while not rospy.is_shutdown() and time.monotonic() - t0 < limit:
            try:
                missing = self._gate_missing(entries)
            except (OSError, xmlrpc.client.Error, rosgraph.MasterException, rospy.ServiceException) as e:
                missing = ["(%s)" % e]
            if not missing:
                break
            time.sleep(0.2)
        if missing:
            rospy.logwarn("collector: %s not ready after %.0f s (%s); starting the sim anyway",
                          names, limit, ", ".join(missing[:5]))
        else:
            rospy.loginfo("collector: %s connected to every publisher after %.1f s: starting the sim",
                          names, time.monotonic() - t0)
        try:
            rospy.wait_for_service("sim/pause", timeout=limit)
            rospy.ServiceProxy("sim/pause", SetBool)(False)
        except (rospy.ROSException, rospy.ServiceException) as e:
            rospy.logerr("collector: cannot un-pause the simulator: %s", e)

    # Callbacks only forward to the machine, stamped with the receive time (ROS time: sim time in sim).
    def _on_collision(self, msg):
        with self.lock:
            self.machine.on_collision(rospy.get_time(), bool(msg.collision), int(msg.kind))

    def _on_bumpiness(self, msg):
        with self.lock:
            self.machine.on_bumpiness(rospy.get_time())

    def _on_odom(self, msg):
        p = msg.pose.pose
        with self.lock:
            self.machine.on_odometry(rospy.get_time(), p.position.x, p.position.y, yaw_of(p.orientation))

    def _on_imu(self, msg):
        tilt = tilt_of(msg, self.node_cfg["imu_mounting"])
        if tilt is None:
            return
        with self.lock:
            self.machine.on_imu(rospy.get_time(), tilt)

    def _on_resume(self, _req):
        with self.lock:
            ok, text = self.machine.operator_resume(rospy.get_time())
        rospy.loginfo("collector: resume request: %s", text)
        return TriggerResponse(success=ok, message=text)

    def _call_reset(self):
        ok, text = False, ""
        try:
            self.reset_proxy.wait_for_service(timeout=self.node_cfg["reset_service_timeout_s"])
            res = self.reset_proxy(ResetRobotRequest(random=True))
            ok, text = bool(res.success), "%s (x %.2f, y %.2f, yaw %.2f)" % (res.message, res.x_m, res.y_m,
                                                                             res.yaw_rad)
        except (rospy.ROSException, rospy.ServiceException) as e:
            text = "sim/reset unavailable: %s" % e
        with self.lock:
            self.machine.on_sim_reset_result(rospy.get_time(), ok, text)
        (rospy.loginfo if ok else rospy.logwarn)("collector: sim/reset: %s", text)

    def _tick(self, _event):
        t = rospy.get_time()
        if t <= 0.0:
            return         # sim time has not started (no /clock yet)
        prev = self.last_state     # state at the previous tick (callbacks change it in between, too)
        with self.lock:
            v, w = self.machine.update(t)
            state = self.machine.state
            want_reset = self.reset_proxy is not None and self.machine.take_sim_reset_request(t)
            status = self.machine.status()
            message = self.machine.message
            summary = self.machine.summary()
            done = self.machine.done
        self.last_state = state
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        self.cmd_pub.publish(cmd)
        if state != prev:
            log = rospy.logwarn if state in (State.FLIPPED, State.STALE) else rospy.loginfo
            log("collector: %s -> %s: %s", prev.name, state.name, message)
        if want_reset:
            threading.Thread(target=self._call_reset, daemon=True).start()
        if self.next_status_t is None or t >= self.next_status_t or state != prev:
            self._publish_status(status)
            self.next_status_t = t + 1.0 / self.node_cfg["status_rate_hz"]
        now = time.monotonic()
        if now - self.last_log_wall >= self.node_cfg["log_period_s"]:
            self.last_log_wall = now
            rospy.loginfo(summary)
        if done:
            # Grace in ROS time (at rtf 0 a wall-clock grace would record many idle sim seconds), but at
            # least 0.2 s of wall time for the final status to reach the recorder.
            if self.done_wall is None:
                self.done_wall, self.done_t = now, t
                self._publish_status(status)
                rospy.loginfo(summary)
                rospy.loginfo("collector: duration reached; exiting in %.1f s",
                              self.node_cfg["shutdown_grace_s"])
            elif t - self.done_t >= self.node_cfg["shutdown_grace_s"] and now - self.done_wall >= 0.2:
                rospy.signal_shutdown("collection duration reached")

    def _publish_status(self, status):
        msg = CollectorStatus(**status)
        msg.header.stamp = rospy.Time.now()
        self.status_pub.publish(msg)

    def _stop_robot(self):
        try:
            self.cmd_pub.publish(Twist())
        except rospy.ROSException:
            pass


def main():
    rospy.init_node("collector")
    try:
        Collector()
    except ValueError as e:
        rospy.logfatal("collector: bad configuration: %s", e)
        raise SystemExit(2)
    rospy.spin()
