"""The sim node's ROS shell: wraps badgr_sim.Simulator and publishes what a Jackal publishes, plus /clock and
sim ground truth (the one module of the package that imports rospy; ``nodes/sim_node`` runs ``main``).

Single-threaded stepping loop; callbacks only store the latest command or queue a request. In real time the
loop follows the wall clock (the rtf cap); in lockstep (``~lockstep``) it stops at every tick of
``badgr_sim.lockstep``, publishes sim/lockstep and waits for the planner's cmd_vel_stamped of that tick.
The parameters are read by ``node_settings`` (ROS-free). See the package README for topics, services and
parameters.
"""
import math
import threading
import time
import warnings

import rospy
import rospy.impl.simtime
from badgr_msgs.msg import Heading, LockstepTick, SimGroundTruth
from badgr_msgs.srv import ResetRobot, ResetRobotResponse, StepSim, StepSimResponse
from geometry_msgs.msg import TransformStamped, Twist, TwistStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, NavSatFix, NavSatStatus
from std_srvs.srv import SetBool, SetBoolResponse
from tf2_msgs.msg import TFMessage

from . import glsetup

glsetup.choose_backend()
from . import node_settings as NS  # noqa: E402
from . import world as W  # noqa: E402
from .lockstep import Lockstep  # noqa: E402
from .simulator import Simulator, sensor_frames  # noqa: E402


def _stamp(t):
    return rospy.Time.from_sec(t)


def _yaw_quat(msg_q, yaw):
    msg_q.x, msg_q.y, msg_q.z, msg_q.w = 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)


def _set_quat(msg_q, wxyz):
    msg_q.w, msg_q.x, msg_q.y, msg_q.z = (float(v) for v in wxyz)


class SimNode:
    """The simulator, its publishers, the cmd_vel subscriber, the sim/* services and the stepping loop."""

    def __init__(self, settings):
        """``settings``: a node_settings.NodeSettings (``read_settings()`` reads it from the private
        parameters). Refuses to start (SystemExit naming the cause) when the world cannot be built."""
        self.config = settings.config
        try:
            world = NS.build_world(settings)
        except NS.SettingsError as e:
            raise SystemExit("badgr_sim: %s" % e)
        save_to = NS.save_world_path(settings)
        if save_to:
            W.save(world, save_to)
            rospy.loginfo("badgr_sim: world description saved to %s", save_to)
        self.rtf = settings.rtf
        self.auto_reset_on_flip = settings.auto_reset_on_flip
        self.publish_ground_truth = settings.publish_ground_truth
        try:
            self.sim = Simulator(world, self.config)
        except (W.WorldError, ValueError) as e:
            raise SystemExit("badgr_sim: %s" % e)
        if not W.is_free(world, world["start"]["x"], world["start"]["y"], terrain=self.sim.terrain):
            rospy.logwarn("badgr_sim: the start pose %s is not free", world["start"])
        rospy.loginfo("badgr_sim: world %s (seed %d, %g x %g m, %d obstacles), rtf cap %s", world["name"],
                      world["seed"], world["size_m"][0], world["size_m"][1], len(world["obstacles"]),
                      "none" if self.rtf == 0 else "%g" % self.rtf)
        self.lock = threading.Lock()
        self.paused = settings.start_paused
        self.step_requests = []
        self.cmd = None
        self.was_flipped = False
        self.settings = settings
        # lockstep: the planner's answer for the tick waited on (guarded by answer_cv)
        self.lockstep = Lockstep(settings.lockstep_period_s, settings.latency_s,
                                 self.sim.control_period_s) if settings.lockstep else None
        self.answer_cv = threading.Condition()
        self.waiting_for = None          # the tick's stamp (rospy.Time)
        self.answer = None               # (linear, angular) of that tick
        self.published = {}              # LockstepTick field -> stamp of the newest message published
        self._make_messages()
        self._make_publishers()
        if self.lockstep:
            self.pub_tick = rospy.Publisher("sim/lockstep", LockstepTick, queue_size=None)
            rospy.Subscriber("cmd_vel_stamped", TwistStamped, self._on_answer, queue_size=5)
            rospy.loginfo("badgr_sim: lockstep: a tick every %g s of sim time, commands %g s after it",
                          settings.lockstep_period_s, settings.latency_s)
        else:
            rospy.Subscriber("cmd_vel", Twist, self._on_cmd, queue_size=1)
        rospy.Service("sim/reset", ResetRobot, self._on_reset)
        rospy.Service("sim/pause", SetBool, self._on_pause)
        rospy.Service("sim/step", StepSim, self._on_step)

    # ---------------------------------------------------------------------------------------- messages
    def _make_publishers(self):
        # Synchronous publishers (queue_size=None): rospy's queued publishers drop messages when a subscriber
        # falls behind and call sched_yield after every message (a quarter of this loop's time on a loaded
        # machine). Synchronous writes never drop and slow the sim down to the slowest subscriber instead,
        # which is what a recorder of sim data wants. rospy warns about the missing queue_size: silenced.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SyntaxWarning)
            pub = rospy.Publisher
            self.pub_clock = pub("/clock", Clock, queue_size=None)
            self.pub_image = pub("camera/image_raw", Image, queue_size=None)
            self.pub_info = pub("camera/camera_info", CameraInfo, queue_size=None)
            self.pub_scan = pub("scan", LaserScan, queue_size=None)
            self.pub_imu = pub("imu/data", Imu, queue_size=None)
            self.pub_odom = pub("odometry/filtered", Odometry, queue_size=None)
            self.pub_fix = pub("navsat/fix", NavSatFix, queue_size=None)
            self.pub_heading = pub("compass/heading", Heading, queue_size=None)
            self.pub_gt = pub("sim/ground_truth/state", SimGroundTruth, queue_size=None)
            self.pub_tf = pub("tf", TFMessage, queue_size=None)
            self.pub_tf_static = pub("tf_static", TFMessage, queue_size=None, latch=True)
        static = TFMessage()
        for child, (xyz, q) in sensor_frames().items():
            t = TransformStamped()
            t.header.frame_id = "camera_link" if child == "camera_optical_frame" else "base_link"
            t.child_frame_id = child
            t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
            _set_quat(t.transform.rotation, q)
            static.transforms.append(t)
        self.pub_tf_static.publish(static)

    def _make_messages(self):
        c = self.config
        self.m_clock = Clock()
        self.m_image = Image(height=c.camera_height, width=c.camera_width, encoding="rgb8", is_bigendian=0,
                             step=3 * c.camera_width)
        self.m_image.header.frame_id = "camera_optical_frame"
        fx, fy, cx, cy = self.sim.camera_intrinsics()
        model, dist = self.sim.camera_distortion()
        self.m_info = CameraInfo(height=c.camera_height, width=c.camera_width, distortion_model=model,
                                 D=dist, K=[fx, 0, cx, 0, fy, cy, 0, 0, 1],
                                 R=[1, 0, 0, 0, 1, 0, 0, 0, 1],
                                 P=[fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0])
        self.m_info.header.frame_id = "camera_optical_frame"
        inc = self.sim.lidar_angle_increment
        self.m_scan = LaserScan(angle_min=self.sim.lidar_angle_min,
                                angle_max=self.sim.lidar_angle_min + (c.lidar_beams - 1) * inc,
                                angle_increment=self.sim.lidar_angle_increment, time_increment=0.0,
                                scan_time=1.0 / c.lidar_rate_hz, range_min=c.lidar_range_min_m,
                                range_max=c.lidar_range_max_m)
        self.m_scan.header.frame_id = "laser"
        self.m_imu = Imu()
        self.m_imu.header.frame_id = "imu_link"
        self.m_imu.orientation_covariance = [c.orientation_noise_rad ** 2 + 1e-9, 0, 0, 0,
                                             c.orientation_noise_rad ** 2 + 1e-9, 0, 0, 0,
                                             c.orientation_noise_rad ** 2 + 1e-9]
        gv = c.gyro_noise_radps ** 2 + c.gyro_bias_radps ** 2 + 1e-9
        self.m_imu.angular_velocity_covariance = [gv, 0, 0, 0, gv, 0, 0, 0, gv]
        av = c.accel_noise_mps2 ** 2 + 1e-9
        self.m_imu.linear_acceleration_covariance = [av, 0, 0, 0, av, 0, 0, 0, av]
        self.m_odom = Odometry()
        self.m_odom.header.frame_id = "odom"
        self.m_odom.child_frame_id = "base_link"
        pc = [0.0] * 36
        for i, v in enumerate((0.01, 0.01, 1e6, 1e6, 1e6, 0.03)):
            pc[7 * i] = v
        self.m_odom.pose.covariance = pc
        tc = [0.0] * 36
        for i, v in enumerate((0.001, 1e-4, 1e6, 1e6, 1e6, gv)):
            tc[7 * i] = v
        self.m_odom.twist.covariance = tc
        self.m_tf = TFMessage(transforms=[TransformStamped()])
        self.m_tf.transforms[0].header.frame_id = "odom"
        self.m_tf.transforms[0].child_frame_id = "base_link"
        self.m_fix = NavSatFix()
        self.m_fix.header.frame_id = "base_link"
        self.m_fix.status.status = NavSatStatus.STATUS_FIX
        self.m_fix.status.service = NavSatStatus.SERVICE_GPS
        self.m_fix.position_covariance_type = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
        self.m_heading = Heading()
        self.m_heading.header.frame_id = "base_link"
        self.m_gt = SimGroundTruth()
        self.m_gt.header.frame_id = "world"

    def _publish(self, r):
        # messages are only filled for topics somebody listens to (filling costs more than the physics)
        n = self._subscribed
        for s in r.imu if n(self.pub_imu) else ():
            m = self.m_imu
            m.header.stamp = _stamp(s.stamp)
            _set_quat(m.orientation, s.orientation_wxyz)
            w = s.angular_velocity
            m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = (float(v) for v in w)
            a = s.linear_acceleration
            m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = (float(v) for v in a)
            self.pub_imu.publish(m)
        for s in r.odom if n(self.pub_odom) or n(self.pub_tf) else ():
            m = self.m_odom
            m.header.stamp = _stamp(s.stamp)
            m.pose.pose.position.x, m.pose.pose.position.y = s.x, s.y
            _yaw_quat(m.pose.pose.orientation, s.yaw)
            m.twist.twist.linear.x, m.twist.twist.angular.z = s.v, s.w
            self.pub_odom.publish(m)
            t = self.m_tf.transforms[0]
            t.header.stamp = m.header.stamp
            t.transform.translation.x, t.transform.translation.y = s.x, s.y
            t.transform.rotation = m.pose.pose.orientation
            self.pub_tf.publish(self.m_tf)
            self.published["odom_stamp"] = m.header.stamp
        for s in r.scan if n(self.pub_scan) else ():
            self.m_scan.header.stamp = _stamp(s.stamp)
            self.m_scan.ranges = s.ranges.tolist()
            self.pub_scan.publish(self.m_scan)
            self.published["scan_stamp"] = self.m_scan.header.stamp
        for s in r.image if n(self.pub_image) or n(self.pub_info) else ():
            st = _stamp(s.stamp)
            self.m_image.header.stamp = st
            self.m_image.data = s.rgb.tobytes()
            self.pub_image.publish(self.m_image)
            self.m_info.header.stamp = st
            self.pub_info.publish(self.m_info)
            self.published["image_stamp"] = st
        for s in r.gps if n(self.pub_fix) else ():
            m = self.m_fix
            m.header.stamp = _stamp(s.stamp)
            m.latitude, m.longitude, m.altitude = s.latitude_deg, s.longitude_deg, s.altitude_m
            m.position_covariance = [s.variance_m2, 0, 0, 0, s.variance_m2, 0, 0, 0, 4 * s.variance_m2]
            self.pub_fix.publish(m)
            self.published["fix_stamp"] = m.header.stamp
        for s in r.compass if n(self.pub_heading) else ():
            self.m_heading.header.stamp = _stamp(s.stamp)
            self.m_heading.heading_rad, self.m_heading.variance_rad2 = s.heading_rad, s.variance_rad2
            self.pub_heading.publish(self.m_heading)
            self.published["heading_stamp"] = self.m_heading.header.stamp
        for g in r.ground_truth:
            if self.publish_ground_truth and n(self.pub_gt):
                m = self.m_gt
                m.header.stamp = _stamp(g.stamp)
                p = m.pose.position
                p.x, p.y, p.z = (float(v) for v in g.position)
                _set_quat(m.pose.orientation, g.orientation_wxyz)
                lv, av = m.twist.linear, m.twist.angular
                lv.x, lv.y, lv.z = (float(v) for v in g.linear_velocity_body)
                av.x, av.y, av.z = (float(v) for v in g.angular_velocity_body)
                m.in_contact, m.contact_geom = g.in_contact, g.contact_geom
                m.contact_force_n = g.contact_force_n
                m.terrain, m.flipped = g.terrain, g.flipped
                self.pub_gt.publish(m)
            if g.flipped and not self.was_flipped:
                rospy.logwarn("badgr_sim: robot flipped at (%.1f, %.1f)", g.position[0], g.position[1])
                if self.auto_reset_on_flip:
                    x, y, yaw = self.sim.random_free_pose()
                    self.sim.reset_pose(x, y, yaw)
            self.was_flipped = g.flipped
        self.m_clock.clock = _stamp(r.time)
        self.pub_clock.publish(self.m_clock)

    @staticmethod
    def _subscribed(pub):
        return pub.get_num_connections() > 0

    # --------------------------------------------------------------------------------------- callbacks
    def _on_cmd(self, msg):
        self.cmd = (msg.linear.x, msg.angular.z)

    def _on_reset(self, req):
        with self.lock:
            try:
                if req.random:
                    x, y, yaw = self.sim.random_free_pose()
                else:
                    x, y, yaw = req.x_m, req.y_m, req.yaw_rad
                    if not W.is_free(self.sim.world, x, y, terrain=self.sim.terrain):
                        return ResetRobotResponse(False, "pose (%.2f, %.2f) is not free" % (x, y), x, y, yaw)
                self.sim.reset_pose(x, y, yaw)
            except (ValueError, RuntimeError) as e:
                return ResetRobotResponse(False, str(e), req.x_m, req.y_m, req.yaw_rad)
            self.cmd = None
            self.was_flipped = False
        return ResetRobotResponse(True, "robot placed at (%.2f, %.2f, %.2f)" % (x, y, yaw), x, y, yaw)

    def _on_answer(self, msg):
        with self.answer_cv:
            w = self.waiting_for
            if w is not None and self.answer is None and abs((msg.header.stamp - w).to_sec()) < 1e-6:
                self.answer = (msg.twist.linear.x, msg.twist.angular.z)
                self.answer_cv.notify()

    def _on_pause(self, req):
        if self.lockstep:
            return SetBoolResponse(False, "lockstep: the planner paces the simulator (no pause)")
        self.paused = bool(req.data)
        return SetBoolResponse(True, "paused" if self.paused else "running")

    def _on_step(self, req):
        if not self.paused:
            return StepSimResponse(self.sim.time)
        done = threading.Event()
        self.step_requests.append([int(req.steps), done])
        while not done.wait(0.1):
            if rospy.is_shutdown():
                break
        return StepSimResponse(self.sim.time)

    # -------------------------------------------------------------------------------------------- loop
    def _one(self):
        with self.lock:
            cmd, self.cmd = self.cmd, None
            if cmd is not None:
                self.sim.set_cmd(*cmd)
            r = self.sim.step()
            self._publish(r)

    def _poll_rtf(self):
        """~rtf is live: a new value (e.g. the experiment runner lowering it while the planner misses its
        rate) applies from the next step; an invalid one is refused with a warning and the old value kept."""
        try:
            raw = rospy.get_param("~rtf", self.rtf)
        except (KeyError, OSError):
            raw = None
        try:
            v = NS.parse_rtf(raw)
        except NS.SettingsError as e:
            rospy.logwarn_throttle(10.0, "badgr_sim: ~%s; keeping %g" % (e, self.rtf))
            return False
        if v == self.rtf:
            return False
        rospy.loginfo("badgr_sim: rtf cap %s -> %s", "none" if self.rtf == 0 else "%g" % self.rtf,
                      "none" if v == 0 else "%g" % v)
        self.rtf = v
        return True

    def spin(self):
        try:
            if self.lockstep:
                self._spin_lockstep()
            else:
                self._spin_real_time()
        finally:
            self.sim.close()

    def _spin_lockstep(self):
        """Step to each tick, wait there for the planner's answer, set each command once its latency has
        passed; the rtf cap (if any) still holds the pace down. SystemExit when the planner does not answer
        within lockstep_timeout_s of wall time (lockstep_start_timeout_s for the first answer)."""
        ls = self.lockstep
        pace = _Pace(self)
        self._publish_clock_only()
        first = True
        while not rospy.is_shutdown():
            t = self.sim.time
            if ls.at_tick(t):
                cmd = self._await_answer(t, first)
                if cmd is None:
                    break
                if first:
                    self._await_subscribers()
                first = False
                ls.answered(t, cmd)
                pace.reset()
            due = ls.due(t)
            if due is not None:
                with self.lock:
                    self.sim.set_cmd(*due)
            self._one()
            pace.after_step()

    def _await_answer(self, t, first):
        """Publish the tick at sim time t and wait for the planner's command for it: (linear, angular), or
        None at shutdown. The tick goes out again every second of wall time (the planner may not have been
        connected yet; it answers a repeated tick again)."""
        tick = LockstepTick()
        tick.header.stamp = _stamp(t)
        for field, stamp in self.published.items():
            setattr(tick, field, stamp)
        s = self.settings
        limit = s.lockstep_start_timeout_s if first else s.lockstep_timeout_s
        t0 = time.monotonic()
        with self.answer_cv:
            self.waiting_for, self.answer = tick.header.stamp, None
        while not rospy.is_shutdown():
            self.pub_tick.publish(tick)
            resend = time.monotonic() + 1.0
            with self.answer_cv:
                while self.answer is None and time.monotonic() < min(resend, t0 + limit):
                    self.answer_cv.wait(min(resend, t0 + limit) - time.monotonic())
                if self.answer is not None:
                    self.waiting_for = None
                    return self.answer
            if time.monotonic() >= t0 + limit:
                why = ("badgr_sim: lockstep: no answer from the planner (cmd_vel_stamped) for the tick "
                       "at sim time %.2f s within %g s of wall time (%s): is the planner running?"
                       % (t, limit, "lockstep_start_timeout_s" if first else "lockstep_timeout_s"))
                rospy.logfatal(why)
                raise SystemExit(why)
        return None

    def _await_subscribers(self, limit_s=10.0):
        """Before the first period: wait until every subscriber the master knows for this node's topics is
        connected (the planner's own check counts a link before its handshake ends; a monitor or detector
        may still be connecting): a message of the first period reaches them all on every rerun. After
        limit_s of wall time it goes on with a warning naming the topics."""
        pubs = [p for p in vars(self).values() if isinstance(p, rospy.Publisher)]
        t0 = time.monotonic()
        while not rospy.is_shutdown():
            try:
                _, _, (_, subscribed, _) = rospy.get_master().getSystemState()
            except Exception as e:   # noqa: B902 (the master's XML-RPC: socket errors of several kinds)
                rospy.logwarn("badgr_sim: lockstep: cannot read the master's subscribers (%s)", e)
                return
            wanted = {topic: len(nodes) for topic, nodes in subscribed}
            short = sorted(p.resolved_name for p in pubs
                           if p.get_num_connections() < wanted.get(p.resolved_name, 0))
            if not short:
                return
            if time.monotonic() - t0 > limit_s:
                rospy.logwarn("badgr_sim: lockstep: starting with subscribers of %s not connected after %g s",
                              ", ".join(short), limit_s)
                return
            time.sleep(0.05)

    def _spin_real_time(self):
        wall0, sim0 = time.monotonic(), self.sim.time
        next_poll = wall0 + 1.0
        self._publish_clock_only()
        while not rospy.is_shutdown():
            if time.monotonic() >= next_poll:
                next_poll = time.monotonic() + 1.0
                if self._poll_rtf():
                    wall0, sim0 = time.monotonic(), self.sim.time
            if self.paused:
                if self.step_requests:
                    req = self.step_requests[0]
                    for _ in range(req[0]):
                        self._one()
                    self.step_requests.pop(0)
                    req[1].set()
                else:
                    time.sleep(0.01)
                wall0, sim0 = time.monotonic(), self.sim.time
                continue
            self._one()
            if self.rtf > 0:
                target = wall0 + (self.sim.time - sim0) / self.rtf
                lag = target - time.monotonic()
                if lag > 0:
                    time.sleep(lag)
                elif lag < -0.5:          # far behind the cap: do not try to catch up in a burst
                    wall0, sim0 = time.monotonic(), self.sim.time

    def _publish_clock_only(self):
        self.m_clock.clock = _stamp(self.sim.time)
        self.pub_clock.publish(self.m_clock)


class _Pace:
    """The rtf cap in lockstep: after each step, sleep while sim time runs ahead of rtf x wall time since the
    last reset (a tick's wait resets it; the planner's time is never made up for). ~rtf is polled live."""

    def __init__(self, node):
        self.node = node
        self.next_poll = time.monotonic() + 1.0
        self.reset()

    def reset(self):
        self.wall0, self.sim0 = time.monotonic(), self.node.sim.time

    def after_step(self):
        node = self.node
        if time.monotonic() >= self.next_poll:
            self.next_poll = time.monotonic() + 1.0
            if node._poll_rtf():
                self.reset()
        if node.rtf > 0:
            lag = self.wall0 + (node.sim.time - self.sim0) / node.rtf - time.monotonic()
            if lag > 0:
                time.sleep(lag)


def read_settings():
    """The node's NodeSettings from its private parameters; SystemExit naming a bad one."""
    try:
        return NS.read(rospy.get_param("~", {}))
    except NS.SettingsError as e:
        raise SystemExit("badgr_sim: %s" % e)


def main():
    rospy.init_node("sim")
    # This node is the clock source and never reads /clock; with /use_sim_time set, rospy subscribes to
    # /clock anyway and would deserialize every tick this node publishes (thousands a second at 20x).
    clock_sub = getattr(rospy.impl.simtime, "_clock_sub", None)
    if clock_sub is not None:
        clock_sub.unregister()
    node = SimNode(read_settings())
    node.spin()
