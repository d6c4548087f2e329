"""The simulated Jackal: MuJoCo physics, skid-steer drive, sensors with noise, ground truth.

``Simulator.step(cmd)`` advances one control period and returns the sensor readings that fell due in it.
The sensors and their samples are in ``sensors.py``. No ROS here: the node's shell in ``ros_node.py`` wraps
it, and tests drive it directly. With the same world, config and seed, a sequence of ``step`` calls is
deterministic.
"""
import math
import os
from dataclasses import dataclass, fields

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")
import mujoco  # noqa: E402  (MUJOCO_GL must be set before the import)

from . import geo  # noqa: E402
from . import model as M  # noqa: E402
from . import sensors as S  # noqa: E402
from . import world as W  # noqa: E402
from .sensors import GroundTruth, ImageSample, Readings, ScanSample  # noqa: E402


#: the noise seed's streams, spawned in this order (append new ones at the end to keep the others)
NOISE_STREAMS = ("imu", "odom", "lidar", "gps", "compass", "pose")


class ConfigError(ValueError):
    """An impossible simulator configuration."""


@dataclass
class SimConfig:
    """Simulator settings; names carry their units. Defaults are close to a real Jackal."""
    seed: int = 0                        # noise seed: sensor noise and random poses (never the world) [-]
    timestep_s: float = 0.005            # physics step [s]
    # wheel-ground friction reference time constant (model.WHEEL_FRICTION_TIMECONST_S explains it) [s]
    wheel_friction_timeconst_s: float = M.WHEEL_FRICTION_TIMECONST_S
    control_rate_hz: float = 100.0       # one step() call = one control period; /clock ticks at this rate
    # drive (Jackal: 2.0 m/s, ~4 rad/s; base stops when cmd_vel is older than 0.5 s)
    max_linear_mps: float = 2.0
    max_angular_radps: float = 4.0
    accel_linear_mps2: float = 3.0
    accel_angular_radps2: float = 6.0
    cmd_timeout_s: float = 0.5
    track_multiplier: float = 2.2        # skid-steer effective track / geometric track [-]
    wheel_torque_nm: float = 6.0         # motor torque limit per wheel [N m]
    # thick grass: resistance torque per wheel while the leading edge pushes into fresh thick grass [N m]
    thick_grass_torque_nm: float = 9.0
    thick_grass_ramp_m: float = 0.4      # resistance grows from 0 at a patch's edge to full this deep [m]
    thick_grass_recovery_s: float = 120.0  # trampled thick grass stands up again after this [s]
    # camera
    camera_enabled: bool = True
    camera_rate_hz: float = 10.0
    camera_width: int = 160
    camera_height: int = 120
    camera_fovy_deg: float = 90.0       # pinhole: vertical; 106 deg horizontal at 4:3
    # pinhole (camera_fovy_deg) | fisheye: equidistant (r = f theta), camera_fisheye_fov_deg across the width,
    # black beyond it (the paper's robot carries 170-degree cameras); rendered from 5 cube faces
    camera_model: str = "pinhole"
    camera_fisheye_fov_deg: float = 170.0
    # LIDAR
    lidar_enabled: bool = True
    lidar_rate_hz: float = 10.0
    lidar_beams: int = 360
    lidar_range_min_m: float = 0.1
    lidar_range_max_m: float = 12.0
    lidar_noise_m: float = 0.01
    # IMU
    imu_rate_hz: float = 100.0
    gyro_noise_radps: float = 0.005
    gyro_bias_radps: float = 0.003       # std of the per-run constant gyro bias [rad/s]
    accel_noise_mps2: float = 0.05
    orientation_noise_rad: float = 0.005
    # wheel odometry fused with IMU yaw rate
    odom_rate_hz: float = 50.0
    wheel_scale_error: float = 0.02      # std of the per-run wheel-radius calibration error [-]
    wheel_speed_noise: float = 0.02      # relative white noise on the measured wheel speed [-]
    # GPS
    gps_rate_hz: float = 5.0
    gps_noise_m: float = 0.5             # white noise per axis [m]
    gps_bias_m: float = 1.0              # std of the slowly wandering bias per axis [m]
    gps_bias_tau_s: float = 60.0         # correlation time of that bias [s]
    gps_origin_lat_deg: float = 37.915021
    gps_origin_lon_deg: float = -122.334439
    gps_origin_alt_m: float = 0.0
    # compass
    compass_rate_hz: float = 10.0
    compass_noise_rad: float = 0.02
    compass_bias_rad: float = 0.02       # std of the per-run constant bias [rad]
    # ground truth (off: no ground-truth samples and no obstacle-contact bookkeeping, which only they report;
    # physics and every sensor are unchanged)
    ground_truth_enabled: bool = True
    ground_truth_rate_hz: float = 50.0
    flip_angle_deg: float = 60.0

    def validate(self):
        rates = ("control_rate_hz", "camera_rate_hz", "lidar_rate_hz", "imu_rate_hz", "odom_rate_hz",
                 "gps_rate_hz", "compass_rate_hz", "ground_truth_rate_hz")
        if not (0.0005 <= self.timestep_s <= 0.02):
            raise ConfigError("timestep_s %g is outside [0.0005, 0.02]" % self.timestep_s)
        for r in rates:
            v = getattr(self, r)
            if not (v > 0.0 and v <= 1.0 / self.timestep_s + 1e-9):
                raise ConfigError("%s = %g must be in (0, 1/timestep_s = %g]" % (r, v, 1.0 / self.timestep_s))
        for name in ("max_linear_mps", "max_angular_radps", "accel_linear_mps2", "accel_angular_radps2",
                     "cmd_timeout_s", "track_multiplier", "wheel_torque_nm", "lidar_range_max_m",
                     "wheel_friction_timeconst_s"):
            if not getattr(self, name) > 0:
                raise ConfigError("%s must be > 0" % name)
        if not (8 <= self.camera_width <= 1920 and 8 <= self.camera_height <= 1080):
            raise ConfigError("camera size %dx%d is outside 8x8 .. 1920x1080"
                              % (self.camera_width, self.camera_height))
        if not (10.0 <= self.camera_fovy_deg <= 150.0):
            raise ConfigError("camera_fovy_deg %g is outside [10, 150]" % self.camera_fovy_deg)
        if self.camera_model not in ("pinhole", "fisheye"):
            raise ConfigError("camera_model %r is neither 'pinhole' nor 'fisheye'" % (self.camera_model,))
        if not (90.0 <= self.camera_fisheye_fov_deg <= 180.0):
            raise ConfigError("camera_fisheye_fov_deg %g is outside [90, 180]" % self.camera_fisheye_fov_deg)
        if not (1 <= self.lidar_beams <= 4096):
            raise ConfigError("lidar_beams %d is outside [1, 4096]" % self.lidar_beams)
        if not (0 <= self.lidar_range_min_m < self.lidar_range_max_m):
            raise ConfigError("need 0 <= lidar_range_min_m < lidar_range_max_m")
        for name in ("gyro_noise_radps", "gyro_bias_radps", "accel_noise_mps2", "orientation_noise_rad",
                     "wheel_scale_error", "wheel_speed_noise", "gps_noise_m", "gps_bias_m",
                     "compass_noise_rad", "compass_bias_rad", "lidar_noise_m", "thick_grass_torque_nm"):
            if getattr(self, name) < 0:
                raise ConfigError("%s must be >= 0" % name)
        geo.LocalTangentPlane(self.gps_origin_lat_deg, self.gps_origin_lon_deg)
        return self

    @property
    def steps_per_control(self):
        """Physics steps in one control period (one step() call) [-]."""
        return max(1, int(round(1.0 / (self.control_rate_hz * self.timestep_s))))

    @property
    def control_period_s(self):
        """Sim time of one step() call: whole physics steps, nearest 1 / control_rate_hz [s]."""
        return self.steps_per_control * self.timestep_s

    @classmethod
    def from_dict(cls, d):
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(d) - set(known))
        if unknown:
            raise ConfigError("unknown simulator parameter(s): %s" % ", ".join(unknown))
        kw = {}
        for k, v in d.items():
            t = known[k].type
            kw[k] = (bool(v) if t in (bool, "bool") else int(v) if t in (int, "int") else
                     str(v) if t in (str, "str") else float(v))
        return cls(**kw).validate()


class _Schedule:
    """Fires every ``period`` seconds of sim time (with a tolerance of half a physics step)."""

    def __init__(self, rate_hz, t0, eps):
        self.period = 1.0 / rate_hz
        self.next = t0 + self.period
        self.eps = eps

    def due(self, t):
        if t + self.eps >= self.next:
            self.next += self.period
            if self.next <= t:           # fell behind (e.g. after a pause): skip, never burst
                self.next = t + self.period
            return True
        return False


class Simulator:
    """A Jackal-like skid-steer robot in a MuJoCo world; see the module docstring."""

    WHEELS = ("front_left", "front_right", "rear_left", "rear_right")

    def __init__(self, world, config=None):
        self.config = (config or SimConfig()).validate()
        c = self.config
        self.world = world
        self.model, self.terrain, self.heights = M.compile_model(
            world, timestep=c.timestep_s, camera_fovy_deg=c.camera_fovy_deg,
            wheel_friction_timeconst_s=c.wheel_friction_timeconst_s, camera_faces=c.camera_model == "fisheye")
        m = self.model
        m.actuator_forcerange[:, 0] = -c.wheel_torque_nm
        m.actuator_forcerange[:, 1] = c.wheel_torque_nm
        self.data = mujoco.MjData(m)
        self.ltp = geo.LocalTangentPlane(c.gps_origin_lat_deg, c.gps_origin_lon_deg, c.gps_origin_alt_m)
        self._steps_per_control = c.steps_per_control
        self.control_period_s = c.control_period_s
        self._root_qpos = m.jnt_qposadr[m.joint("root").id]
        self._root_dof = m.jnt_dofadr[m.joint("root").id]
        self._wheel_dof = np.array([m.jnt_dofadr[m.joint("wheel_" + n).id] for n in self.WHEELS])
        self._body = m.body("base_link").id
        # geom classification for contact checks
        robot_bodies = {self._body} | {m.body("wheel_" + n).id for n in self.WHEELS}
        self._is_robot_geom = np.array([m.geom_bodyid[g] in robot_bodies for g in range(m.ngeom)])
        self._is_obstacle_geom = np.array([m.geom(g).name.startswith("obs_") for g in range(m.ngeom)])
        self._obstacle_names = [m.geom(g).name[4:] if self._is_obstacle_geom[g] else ""
                                for g in range(m.ngeom)]
        # thick grass bookkeeping
        thick = self.terrain == W.THICK_GRASS
        self._has_thick = bool(thick.any())
        # cells within 0.8 m of thick grass (the footprint's half-diagonal plus the look-ahead), where the
        # per-period thick-grass bookkeeping runs; elsewhere it is skipped
        near = thick.copy()
        for _ in range(int(np.ceil(0.8 / world["resolution_m"]))):
            near[1:, :] |= near[:-1, :].copy()
            near[:-1, :] |= near[1:, :].copy()
            near[:, 1:] |= near[:, :-1].copy()
            near[:, :-1] |= near[:, 1:].copy()
        self._near_thick = near
        import cv2
        depth = cv2.distanceTransform(thick.astype(np.uint8), cv2.DIST_L2, 5) * world["resolution_m"]
        self._thick_density = np.clip(depth / max(c.thick_grass_ramp_m, 1e-3), 0.0, 1.0)
        self._trampled = np.full(self.terrain.shape, -np.inf)
        # trampled area: the footprint less 0.1 m at each end, so the cells just ahead of the chassis (where
        # the leading-edge samples lie) are never trampled by the robot's own front
        fx, fy = np.meshgrid(np.linspace(-M.CHASSIS_L / 2 + 0.1, M.CHASSIS_L / 2 - 0.1, 5),
                             np.linspace(-M.CHASSIS_W / 2, M.CHASSIS_W / 2, 5))
        self._footprint = np.stack([fx.ravel(), fy.ravel()], 1)
        self._edge_y = np.linspace(-M.CHASSIS_W / 2 + 0.02, M.CHASSIS_W / 2 - 0.02, 5)
        self.thick_grass_resistance = 0.0
        # stiff wheel-joint friction constraints: with MuJoCo's default softness a stalled wheel creeps
        self.model.dof_solref[self._wheel_dof] = (2 * c.timestep_s, 1.0)
        self.model.dof_solimp[self._wheel_dof, :3] = (0.99, 0.999, 0.001)
        self.camera = S.Camera(c, m)
        self._init_state()

    # ------------------------------------------------------------------------------------------- set-up
    def _init_state(self):
        c = self.config
        # One generator per sensor (and one for random poses), spawned from the noise seed in a fixed order:
        # a sensor that is off, or drawn more or less often, never shifts another's noise. The world (terrain,
        # heights, tufts, textures) comes from the world's own seed only.
        streams = np.random.SeedSequence(int(c.seed)).spawn(len(NOISE_STREAMS))
        self.noise_rng = {name: np.random.default_rng(ss) for name, ss in zip(NOISE_STREAMS, streams)}
        self.pose_rng = self.noise_rng["pose"]
        rng = self.noise_rng
        self.time = 0.0
        self._nstep = 0                    # physics steps taken; time = _nstep * timestep (no float drift)
        self._cmd = (0.0, 0.0)
        self._cmd_time = -np.inf
        self.setpoint = np.zeros(2)        # ramped (v, w) actually sent to the wheels
        eps = 0.5 * c.timestep_s
        self._sched = {k: _Schedule(getattr(c, k + "_rate_hz"), 0.0, eps)
                       for k in ("imu", "odom", "lidar", "camera", "gps", "compass", "ground_truth")}
        self.imu = S.Imu(c, self.model, rng["imu"])
        self.wheel_odometry = S.WheelOdometry(c, rng["odom"], self._sched["odom"].period)
        self.lidar = S.Lidar(c, self.model, rng["lidar"])
        self.gps = S.Gps(c, self.ltp, rng["gps"], self._sched["gps"].period)
        self.compass = S.Compass(c, rng["compass"])
        self._contact_latch = (False, "", 0.0)
        self.reset_pose(self.world["start"]["x"], self.world["start"]["y"], self.world["start"]["yaw"])

    def reset_pose(self, x, y, yaw):
        """Place the robot at rest at (x, y, yaw) in the world. Odometry keeps running (like a real robot
        carried elsewhere). Raises ValueError if the pose is outside the world."""
        sx, sy = self.world["size_m"]
        if not (abs(x) < sx / 2 and abs(y) < sy / 2 and math.isfinite(yaw)):
            raise ValueError("pose (%g, %g, %g) is outside the world (%g x %g m)" % (x, y, yaw, sx, sy))
        d = self.data
        q = self._root_qpos
        # rest the wheels on the highest ground under the footprint (a drop would show as an IMU impact)
        i, j = self._cell(np.array([x, y]))
        k = int(math.ceil(0.35 / self.world["resolution_m"]))
        ground = float(self.heights[max(i - k, 0):i + k + 1, max(j - k, 0):j + k + 1].max())
        d.qpos[q:q + 3] = (x, y, M.WHEEL_R + 0.001 + ground)
        d.qpos[q + 3:q + 7] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        d.qvel[:] = 0.0
        d.qacc_warmstart[:] = 0.0
        d.ctrl[:] = 0.0
        d.qfrc_applied[:] = 0.0
        self.setpoint[:] = 0.0
        self._cmd = (0.0, 0.0)
        self._cmd_time = -np.inf
        self._trampled[:] = -np.inf
        self.model.dof_frictionloss[self._wheel_dof] = 0.0
        self.thick_grass_resistance = 0.0
        # let it settle onto the (soft) contacts for 0.3 s before any sensor sees it: the teleport itself is
        # instantaneous in sim time, and no IMU impact marks it
        t_mj = d.time
        for _ in range(int(round(0.3 / self.config.timestep_s))):
            mujoco.mj_step(self.model, d)
        d.time = t_mj
        d.qvel[:] = 0.0
        mujoco.mj_forward(self.model, d)

    def random_free_pose(self, clearance=W.ROBOT_RADIUS_M + 0.3, tries=2000):
        """A random collision-free pose on drivable ground (not thick grass), from the seeded pose RNG."""
        sx, sy = self.world["size_m"]
        for _ in range(tries):
            x = float(self.pose_rng.uniform(-sx / 2 + 1.0, sx / 2 - 1.0))
            y = float(self.pose_rng.uniform(-sy / 2 + 1.0, sy / 2 - 1.0))
            if W.is_free(self.world, x, y, clearance, self.terrain):
                return x, y, float(self.pose_rng.uniform(-math.pi, math.pi))
        raise RuntimeError("no free pose found in %d tries" % tries)

    def close(self):
        self.camera.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # --------------------------------------------------------------------------------------------- step
    def set_cmd(self, linear_mps, angular_radps):
        """A new velocity command, stamped now; it times out after cmd_timeout_s of sim time."""
        if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
            return   # a NaN command is ignored (the previous one times out)
        c = self.config
        self._cmd = (float(np.clip(linear_mps, -c.max_linear_mps, c.max_linear_mps)),
                     float(np.clip(angular_radps, -c.max_angular_radps, c.max_angular_radps)))
        self._cmd_time = self.time

    @property
    def cmd_active(self):
        return self.time - self._cmd_time <= self.config.cmd_timeout_s + 1e-9

    def step(self, cmd=None):
        """Advance one control period. ``cmd`` = (linear m/s, angular rad/s) sets a new command first;
        None keeps the last one (which stops the robot once it is older than cmd_timeout_s)."""
        if cmd is not None:
            self.set_cmd(*cmd)
        c = self.config
        m, d = self.model, self.data
        out = Readings(time=self.time)
        tv, tw = self._cmd if self.cmd_active else (0.0, 0.0)
        dt = self.control_period_s
        lv, lw = c.accel_linear_mps2 * dt, c.accel_angular_radps2 * dt
        v = self.setpoint[0] + min(max(tv - self.setpoint[0], -lv), lv)
        w = self.setpoint[1] + min(max(tw - self.setpoint[1], -lw), lw)
        self.setpoint[0], self.setpoint[1] = v, w
        half_track = 0.5 * M.TRACK * c.track_multiplier
        left, right = (v - w * half_track) / M.WHEEL_R, (v + w * half_track) / M.WHEEL_R
        d.ctrl[0] = d.ctrl[2] = left
        d.ctrl[1] = d.ctrl[3] = right
        if self._has_thick:
            self._thick_grass(v)
        for _ in range(self._steps_per_control):
            mujoco.mj_step(m, d)
            self._nstep += 1
            self.time = self._nstep * c.timestep_s
            if d.ncon and c.ground_truth_enabled:
                self._check_contacts()
            self._sensors(out)
        out.time = self.time
        return out

    def _check_contacts(self):
        d = self.data
        g = d.contact.geom[:d.ncon]
        hit = (self._is_robot_geom[g[:, 0]] & self._is_obstacle_geom[g[:, 1]]) | \
              (self._is_robot_geom[g[:, 1]] & self._is_obstacle_geom[g[:, 0]])
        if hit.any():
            i = int(np.argmax(hit))
            f6 = np.zeros(6)
            mujoco.mj_contactForce(self.model, d, i, f6)
            other = g[i, 1] if self._is_obstacle_geom[g[i, 1]] else g[i, 0]
            force = abs(float(f6[0]))
            if not self._contact_latch[0] or force > self._contact_latch[2]:
                self._contact_latch = (True, self._obstacle_names[other], force)

    def _cell(self, xy):
        sx, sy = self.world["size_m"]
        res = self.world["resolution_m"]
        ny, nx = self.terrain.shape
        if np.ndim(xy) == 1:
            j = min(max(int(round((xy[0] + sx / 2) / res)), 0), nx - 1)
            i = min(max(int(round((xy[1] + sy / 2) / res)), 0), ny - 1)
            return i, j
        j = np.clip(np.rint((xy[..., 0] + sx / 2) / res).astype(int), 0, nx - 1)
        i = np.clip(np.rint((xy[..., 1] + sy / 2) / res).astype(int), 0, ny - 1)
        return i, j

    def _thick_grass(self, v_set):
        """Thick grass: while the leading edge (in the driving direction) pushes into fresh thick grass, a
        resistance torque on every wheel (skid-steer sides are chained) opposes its rotation; the cells under
        the chassis get trampled, so backing out along the own track or turning away is free."""
        c = self.config
        d = self.data
        pos = d.xpos[self._body]
        i, j = self._cell(pos[:2])
        if not self._near_thick[i, j]:
            if self.thick_grass_resistance:
                self.model.dof_frictionloss[self._wheel_dof] = 0.0
                self.thick_grass_resistance = 0.0
            return
        R = d.xmat[self._body].reshape(3, 3)
        rot = R[:2, :2]
        fp = pos[:2] + self._footprint @ rot.T
        i, j = self._cell(fp)
        self._trampled[i, j] = self.time
        frac = 0.0
        if abs(v_set) > 0.05:
            sgn = 1.0 if v_set > 0 else -1.0
            ahead = M.CHASSIS_L / 2 + 0.02
            edge = np.stack([np.full(self._edge_y.size, sgn * ahead), self._edge_y], 1)
            ep = pos[:2] + edge @ rot.T
            i, j = self._cell(ep)
            fresh = self.time - self._trampled[i, j] > c.thick_grass_recovery_s
            # the grass gets denser with depth: full resistance thick_grass_ramp_m inside the patch edge
            frac = float((fresh * self._thick_density[i, j]).mean())
        self.thick_grass_resistance = frac
        # dry friction in the wheel joints, solved implicitly by MuJoCo's constraint solver (an explicit
        # torque updated once per control period would chatter)
        self.model.dof_frictionloss[self._wheel_dof] = frac * c.thick_grass_torque_nm

    # ------------------------------------------------------------------------------------------ sensors
    def _sensors(self, out):
        t = self.time
        s = self._sched
        d = self.data
        if s["imu"].due(t):
            out.imu.append(self.imu.read(d, t))
        if s["odom"].due(t):
            out.odom.append(self.wheel_odometry.read(d.qvel[self._wheel_dof], self.imu.last_gyro[2], t))
        if s["ground_truth"].due(t) and self.config.ground_truth_enabled:
            out.ground_truth.append(self.ground_truth(t))
        if s["lidar"].due(t) and self.config.lidar_enabled:
            out.scan.append(ScanSample(t, self.scan()))
        if s["camera"].due(t) and self.config.camera_enabled:
            out.image.append(ImageSample(t, self.render()))
        if s["gps"].due(t):
            out.gps.append(self.gps.read(d.xpos[self._body], t))
        if s["compass"].due(t):
            out.compass.append(self.compass.read(d.xquat[self._body], t))

    def ground_truth(self, t=None):
        d = self.data
        q = self._root_qpos
        R = d.xmat[self._body].reshape(3, 3)
        dof = self._root_dof
        v_world = d.qvel[dof:dof + 3]
        i, j = self._cell(d.xpos[self._body][:2])
        contact, name, force = self._contact_latch
        self._contact_latch = (False, "", 0.0)
        wheel = float(d.qvel[self._wheel_dof].mean()) * M.WHEEL_R
        return GroundTruth(self.time if t is None else t, d.qpos[q:q + 3].copy(), d.qpos[q + 3:q + 7].copy(),
                           R.T @ v_world, d.qvel[dof + 3:dof + 6].copy(), contact, name, force,
                           int(self.terrain[i, j]), self.flipped, wheel)

    @property
    def flipped(self):
        R = self.data.xmat[self._body].reshape(3, 3)
        return bool(R[2, 2] < math.cos(math.radians(self.config.flip_angle_deg)))

    @property
    def lidar_angle_min(self):
        return self.lidar.angle_min

    @property
    def lidar_angle_increment(self):
        return self.lidar.angle_increment

    def scan(self):
        """One LIDAR sweep: ranges [beams] (float32), +inf where no return; noisy, clipped to range_min."""
        return self.lidar.read(self.model, self.data)

    def render(self):
        """The front camera image, uint8 [height, width, 3]."""
        return self.camera.render(self.data)

    def camera_intrinsics(self):
        """(fx, fy, cx, cy) of the camera [px] (fisheye: the equidistant model's f, r = f theta)."""
        return self.camera.intrinsics()

    def camera_distortion(self):
        """(ROS distortion_model, D): ("plumb_bob", 5 zeros) or ("equidistant", 4 zeros: r = f theta)."""
        return self.camera.distortion()


def sensor_frames():
    """Static transforms base_link -> sensor frames: {frame: (xyz, quaternion wxyz)}.
    camera_link is x forward (REP 103, pitched down), camera_optical_frame is z forward, x right, y down."""
    p = math.radians(M.CAMERA_PITCH_DEG)
    cam = (math.cos(p / 2), 0.0, math.sin(p / 2), 0.0)       # pitch down = +rotation about y
    optical = (0.5, -0.5, 0.5, -0.5)                           # x forward -> z forward, x right, y down
    return {"imu_link": (M.IMU_POS, (1.0, 0.0, 0.0, 0.0)),
            "laser": (M.LASER_POS, (1.0, 0.0, 0.0, 0.0)),
            "camera_link": (M.CAMERA_POS, cam),
            "camera_optical_frame": ((0.0, 0.0, 0.0), optical)}
