"""One world run in-process: badgr_sim's Simulator driven by the collector's state machine (random walk,
reset manoeuvres, flips with a random-pose reset, as collect.launch runs them) and labelled by the
detectors (generate.detectors), recorded into the streams export reads from a bag (bagio.Streams).

What ROS would carry, here a call: the simulator's samples go to the detectors and the collector stamped
with their sensor time; the collector ticks at its rate_hz on the control grid and its command takes
effect from the next control period; collector/status is recorded at status_rate_hz and at each state
change; a flip's sim/reset places the robot at a random free pose at once.

The camera renders only what the dataset keeps: one frame per 4 Hz label step t_k = t_0 + k dt while the
collector is DRIVING (every other step is dropped by the labels as "not driving"; its image entry has no
pixels). t_0 is the first label-grid tick at which every required stream has a message, and the frames
are stamped t_0 + k dt, so the labels' step grid is exactly these frames' stamps (a frame is the sim state
at its tick: within a float rounding of its stamp).
"""
import os

from badgr_learning.bagio import Streams, collision_row, resize_rgb
from badgr_learning.collector.params import split_params
from badgr_learning.collector.state_machine import CollectorStateMachine, State
from badgr_learning.orientation import tilt_of_accel

SIM_PACKAGE = 'badgr_sim'


def _package_file(package, *parts):
    """A file of a ROS package: rospkg's path, or the source tree beside this package."""
    try:
        import rospkg
        root = rospkg.RosPack().get_path(package)
    except Exception:  # no ROS environment: the source tree layout
        here = os.path.dirname(os.path.abspath(__file__))
        root = os.path.normpath(os.path.join(here, '..', '..', '..', '..', package))
    return os.path.join(root, *parts)


def _yaml(path):
    import yaml
    with open(path) as f:
        return yaml.safe_load(f) or {}


def sim_config(run, overrides, ground_truth=False):
    """The SimConfig sim.launch gives (config/sim.yaml over the defaults), the plan's overrides, the run's
    seed and camera. The simulator's own camera schedule is off (the run renders the frames it keeps), and
    so is its ground truth unless asked for (nothing of a dataset comes from it: generate.truth checks the
    labels with it), and its LIDAR where no detector reads it (detector imu: the scans only feed the LIDAR
    collision detector; each sensor has its own noise stream, so the other sensors' samples, and the file,
    are the same either way)."""
    from badgr_sim.simulator import SimConfig
    d = _yaml(_package_file(SIM_PACKAGE, 'config', 'sim.yaml'))
    d.update(overrides)
    d.update(seed=run.seed, camera_model=run.camera, camera_enabled=False,
             ground_truth_enabled=bool(ground_truth),
             lidar_enabled=run.detector in ('lidar', 'both'))
    return SimConfig.from_dict(d)


def collector_params(run, profile, overrides, collector_yaml=None):
    """The collector's private parameters as collect.launch loads them: config/collector.yaml, the robot
    profile, the plan's overrides, then robot, seed and duration of the run."""
    raw = dict(collector_yaml if collector_yaml is not None else _yaml(_package_file(
        'badgr_learning', 'config', 'collector.yaml')))
    raw.update(profile)
    raw.update(overrides)
    raw.update(robot='sim', seed=int(run.seed), duration_s=float(run.duration_s))
    return raw


class WorldRun:
    """Simulator, collector and detectors of one run; `run()` returns (Streams, frames, summary).

    settings: the export settings (label rate, image size, required streams); detectors: a factory
    (on_collision, on_bumpiness) -> an object with imu_sample, command, odometry, scan and
    set_scan_geometry (generate.detectors.RunDetectors). progress(sim_s) is called about once per sim
    second. ground_truth: the simulator's ground truth is on (each control period's samples reach
    `on_ground_truth(samples)`; default: ignored); render False keeps no frames (image entries without
    pixels): both for label checks, never for a dataset."""

    def __init__(self, run, plan, settings, profile, make_detectors, progress=None, ground_truth=False,
                 render=True):
        from badgr_sim.simulator import Simulator
        self.run_spec = run
        self.settings = settings
        node, walk_cfg, machine_cfg = split_params(collector_params(run, profile, plan.collector))
        self.node = node
        self.machine = CollectorStateMachine(machine_cfg, walk_cfg, rng=int(run.seed),
                                             tick_period_s=1.0 / node['rate_hz'])
        self.sim = Simulator(run.world_description(), sim_config(run, plan.sim, ground_truth))
        self.render = render
        self.progress = progress
        self.s = Streams()
        self.frames = []               # per image entry: uint8 [h, w, 3] at the export size, or None
        self.det = make_detectors(self._on_collision, self._on_bumpiness)
        self.det.set_scan_geometry(self.sim.lidar_angle_min, self.sim.lidar_angle_increment,
                                   self.sim.config.lidar_range_min_m, self.sim.config.lidar_range_max_m)
        period = self.sim.control_period_s
        self._tick_every = self._periods(1.0 / node['rate_hz'], period, 'the collector\'s rate_hz')
        self._grid_every = self._periods(1.0 / settings.rate_hz, period, 'the label rate_hz')
        self._status_period_s = 1.0 / node['status_rate_hz']
        self.resets = 0

    @staticmethod
    def _periods(interval_s, period_s, what):
        k = interval_s / period_s
        if abs(k - round(k)) > 1e-6 or round(k) < 1:
            raise ValueError('%s (%g s) must be a whole number of simulator control periods (%g s)'
                             % (what, interval_s, period_s))
        return int(round(k))

    # ------------------------------------------------------------------ what the detectors publish
    def _on_collision(self, t, collision, kind):
        self.s.coll_t.append(t)
        self.s.coll.append(collision_row(collision, kind))
        self.machine.on_collision(t, collision, kind)

    def _on_bumpiness(self, t, angular_speed_radps, bumpy):
        self.s.bump_t.append(t)
        self.s.bump.append((angular_speed_radps, float(bumpy)))
        self.machine.on_bumpiness(t)

    # ------------------------------------------------------------------ the loop
    def _readings(self, r):
        """One control period's samples, in the order the simulator produced each kind."""
        s, m, det = self.s, self.machine, self.det
        if r.ground_truth:
            self.on_ground_truth(r.ground_truth)
        mounting = self.node['imu_mounting']
        for i in r.imu:
            det.imu_sample(i.stamp, i.linear_acceleration, i.angular_velocity)
            if m.config.imu_required:
                tilt = tilt_of_accel(i.linear_acceleration, mounting)
                if tilt is not None:
                    m.on_imu(i.stamp, tilt)
        for o in r.odom:
            s.odom_t.append(o.stamp)
            s.odom.append((o.x, o.y, o.yaw))
            det.odometry(o.stamp, o.v)
            m.on_odometry(o.stamp, o.x, o.y, o.yaw)
        for sc in r.scan:
            det.scan(sc.stamp, sc.ranges)
        for g in r.gps:
            s.gps_t.append(g.stamp)
            s.gps.append((g.latitude_deg, g.longitude_deg, g.altitude_m))
        for c in r.compass:
            s.heading_t.append(c.stamp)
            s.heading.append(c.heading_rad)

    def on_ground_truth(self, samples):
        """One control period's badgr_sim GroundTruth samples (only with ground_truth on)."""

    def _tick(self, t, prev_state, next_status_t):
        """The collector's control tick at t: command, status, a requested sim reset."""
        m = self.machine
        v, w = m.update(t)
        self.sim.set_cmd(v, w)
        self.s.cmd_t.append(t)
        self.s.cmd.append((v, w))
        self.det.command(t, v)
        if m.take_sim_reset_request(t):
            try:
                x, y, yaw = self.sim.random_free_pose()
                self.sim.reset_pose(x, y, yaw)
                self.resets += 1
                m.on_sim_reset_result(t, True, 'robot placed at (%.2f, %.2f, %.2f)' % (x, y, yaw))
            except (ValueError, RuntimeError) as e:
                m.on_sim_reset_result(t, False, str(e))
        if next_status_t is None or t >= next_status_t or m.state != prev_state:
            self.s.status_t.append(t)
            self.s.status.append(int(m.state))
            next_status_t = t + self._status_period_s
        return m.state, next_status_t

    def _required_started(self):
        s = self.s
        have = {'cmd_vel': s.cmd_t, 'odometry': s.odom_t, 'collision': s.coll_t, 'bumpiness': s.bump_t,
                'gps': s.gps_t, 'heading': s.heading_t, 'status': s.status_t}
        return all(len(have[k]) for k in self.settings.required if k != 'image')

    def _frame(self):
        h, w = self.settings.image_height, self.settings.image_width
        return resize_rgb(self.sim.render(), h, w)

    def run(self):
        """Drive until the collector is DONE (duration_s of sim time). Returns (streams, frames, summary)."""
        sim, m, s = self.sim, self.machine, self.s
        dt = 1.0 / self.settings.rate_hz
        state, next_status_t = m.state, None
        t_grid0, k_grid = None, 0
        i = 0
        next_progress = 1.0
        while not m.done:
            r = sim.step()
            i += 1
            t = r.time
            self._readings(r)
            before = state
            if i % self._tick_every == 0:
                state, next_status_t = self._tick(t, state, next_status_t)
            if i % self._grid_every == 0:
                if t_grid0 is None and self._required_started():
                    t_grid0 = t
                if t_grid0 is not None:
                    stamp = t_grid0 + k_grid * dt      # = the labels' t_k, float for float
                    k_grid += 1
                    s.image_t.append(stamp)
                    s.image_header_t.append(stamp)
                    s.image_bag_t.append(stamp)
                    s.image_raw.append(None)
                    # the status in effect at t_k is this tick's or (t_k a rounding below the tick's
                    # sim time) the previous one: a frame whenever either is DRIVING
                    driving = State.DRIVING in (before, state)
                    self.frames.append(self._frame() if driving and self.render else None)
            if self.progress is not None and t >= next_progress:
                self.progress(t)
                next_progress += 1.0
        sim.close()
        s.topics = {k: k for k in ('image', 'cmd_vel', 'odometry', 'collision', 'bumpiness', 'gps', 'heading',
                                   'status')}
        s.image_type = 'sensor_msgs/Image'
        s.duration_s = float(sim.time)
        s.message_count = int(sum(len(x) for x in (s.image_t, s.cmd_t, s.odom_t, s.coll_t, s.bump_t, s.gps_t,
                                                   s.heading_t, s.status_t)))
        s.finish()
        status = m.status()
        summary = {k: status[k] for k in ('collisions', 'resets', 'flips', 'distance_m', 'time_collected_s')}
        summary.update(sim_s=float(sim.time), frames_rendered=int(sum(f is not None for f in self.frames)),
                       sim_resets=self.resets)
        return s, self.frames, summary
