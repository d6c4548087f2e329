"""The detectors' C++ cores for Python, and the call sequence of their ROS shells, so that an in-process data
generator labels with exactly the code of the nodelets (no ROS; badgr_drivers._cores is the pybind11 module).

Units: times are seconds of sensor time (header stamps, sim time); accelerations m/s^2 (specific force,
gravity included), angular velocities rad/s, speeds m/s, ranges m, angles rad; vectors are 3-sequences
(x forward, y left, z up: base_link after the mounting, the IMU frame before it).

The cores (each a C++ class of include/badgr_drivers/core/; README "Python binding" lists the calls):
- configs: LidarCollisionConfig, ImuCollisionConfig, BumpinessConfig. `Config.from_dict(params)` reads the
  ROS parameters the shell reads (other keys ignored; TypeError on a wrong type; ValueError with
  validate()'s message on an invalid value); fields, to_dict(), validate() as in C++.
- LidarCollision(config).process(angle_min_rad, angle_increment_rad, range_min_m, range_max_m, ranges)
  -> LidarCollisionResult (ranges: float32, converted if given otherwise).
- ImuCollision(config): add_imu(t_s, accel_mps2, gyro_radps) -> StampVerdict; add_command(t_s,
  linear_mps), add_odometry(t_s, linear_mps) -> bool (False: non-finite, dropped); .result
  (ImuCollisionResult, a copy), reset().
- Bumpiness(config): add_sample(t_s, wx_radps, wy_radps) -> StampVerdict; result() -> BumpinessResult.
- StampGuard(jump_back_s).check(t_s, values_finite=True) -> StampVerdict; admitted(verdict).
- ImuConditioner(ImuMounting.from_rpy(roll, pitch, yaw, accel_scale), GravityCheckConfig()):
  add(t_s, raw_accel, raw_gyro) -> [ImuSample] released after the start-up gravity check.
- PublishGrid(rate_hz).due(t_s); SeverestSince().offer(result), .take(latest).

The shells (LidarCollisionEvents, ImuCollisionEvents, BumpinessEvents below) call these in the order the
nodelets do (src/ros/*.cpp, detector_shell.hpp) and return what each publishes; the label-equivalence test
(test/python/test_bound_cores_match_nodelets.py) holds them to the nodelets on a recorded bag.
"""
from badgr_drivers._cores import (  # noqa: F401 (the API)
    LIDAR_ISSUE_BAD_GEOMETRY, LIDAR_ISSUE_BELOW_MIN, LIDAR_ISSUE_EMPTY, LIDAR_ISSUE_NAN, LIDAR_ISSUE_NEG_INF,
    LIDAR_ISSUE_NO_VALID_BEAM, LIDAR_ISSUE_ZERO, STANDARD_GRAVITY, Bumpiness, BumpinessConfig,
    BumpinessResult, GravityCheckConfig, GravityVerdict, ImuCollision, ImuCollisionConfig, ImuCollisionResult,
    ImuConditioner, ImuEventKind, ImuMounting, ImuSample, LidarCollision, LidarCollisionConfig,
    LidarCollisionResult, PublishGrid, SeverestSince, StampGuard, StampVerdict, accel_scale_of, admitted)

#: badgr_msgs/Collision KIND_CLOSE: the kind of a LIDAR collision (KIND_NONE 0 otherwise).
KIND_CLOSE = 1


def imu_conditioner(imu):
    """The ImuConditioner of an IMU shell from the robot profile's `imu` section (a dict: mounting 'rpy',
    mounting_rpy_rad [roll, pitch, yaw] rad, accel_units 'mps2' | 'g', gravity_check_s s; defaults as the
    shell's). mounting 'tf' needs a tf tree: not available here (ValueError)."""
    mounting = imu.get('mounting', 'rpy')
    if mounting != 'rpy':
        raise ValueError("imu/mounting must be 'rpy' (imu/mounting_rpy_rad) without tf, got %r" % (mounting,))
    rpy = [float(v) for v in imu.get('mounting_rpy_rad', (0.0, 0.0, 0.0))]
    if len(rpy) != 3:
        raise ValueError('imu/mounting_rpy_rad must be a list [roll, pitch, yaw] in rad')
    check = GravityCheckConfig()
    check.window_s = float(imu.get('gravity_check_s', check.window_s))
    err = check.validate()
    if err:
        raise ValueError('imu/' + err)
    return ImuConditioner(ImuMounting.from_rpy(*rpy, accel_scale_of(imu.get('accel_units', 'mps2'))), check)


class LidarCollisionEvents:
    """What the LidarCollisionDetector nodelet publishes on events/collision: one message per usable scan,
    stamped like the scan; kind KIND_CLOSE when `collision`, else 0. params: its ROS parameters."""

    def __init__(self, params):
        self.core = LidarCollision(LidarCollisionConfig.from_dict(params))

    def add_scan(self, angle_min_rad, angle_increment_rad, range_min_m, range_max_m, ranges):
        """The LidarCollisionResult of one scan; None for an unusable one (the nodelet publishes nothing)."""
        r = self.core.process(angle_min_rad, angle_increment_rad, range_min_m, range_max_m, ranges)
        return r if r.usable else None


class ImuCollisionEvents:
    """What the ImuCollisionDetector nodelet publishes on events/collision: at publish_rate_hz (params, 20 by
    default) of IMU time, the most severe state since the previous message, stamped `stamp_s` (the newest
    sample). params: its ROS parameters; imu: the robot profile's imu section (imu_conditioner)."""

    def __init__(self, params, imu):
        self.core = ImuCollision(ImuCollisionConfig.from_dict(params))
        self.conditioner = imu_conditioner(imu)
        self.grid = PublishGrid(float(params.get('publish_rate_hz', 20.0)))
        self.severest = SeverestSince()

    def add_imu(self, t_s, raw_accel, raw_gyro):
        """One raw IMU sample (IMU frame, its units); the ImuCollisionResults due (often none, one per
        publish period; the held first window at once when the gravity check passes)."""
        out = []
        for s in self.conditioner.add(t_s, raw_accel, raw_gyro):
            v = self.core.add_imu(s.t_s, s.accel_mps2, s.gyro_radps)
            if not admitted(v):
                continue
            if v == StampVerdict.JUMP_BACK:  # ImuFeed::admit restarts the grid, the shell its severest state
                self.grid.reset()
                self.severest.reset()
            r = self.core.result
            self.severest.offer(r)
            if self.grid.due(r.stamp_s):
                out.append(self.severest.take(r))
        return out

    def add_command(self, t_s, linear_mps):
        """The executed forward command [m/s] received at t [s]: dated no earlier than the newest IMU sample,
        as the shell dates cmd_vel (it has no stamp). False if non-finite (dropped)."""
        r = self.core.result
        return self.core.add_command(max(t_s, r.stamp_s if r.valid else 0.0), linear_mps)

    def add_odometry(self, t_s, linear_mps):
        """Odometry forward speed [m/s] stamped t [s]. False if non-finite (dropped)."""
        return self.core.add_odometry(t_s, linear_mps)


class BumpinessEvents:
    """What the BumpinessLabeller nodelet publishes on events/bumpiness: at publish_rate_hz (params, 20 by
    default) of IMU time, the window's BumpinessResult stamped `newest_stamp_s`. params: its ROS parameters;
    imu: the robot profile's imu section (imu_conditioner)."""

    def __init__(self, params, imu):
        self.core = Bumpiness(BumpinessConfig.from_dict(params))
        self.conditioner = imu_conditioner(imu)
        self.grid = PublishGrid(float(params.get('publish_rate_hz', 20.0)))

    def add_imu(self, t_s, raw_accel, raw_gyro):
        """One raw IMU sample (IMU frame, its units); the BumpinessResults due."""
        out = []
        for s in self.conditioner.add(t_s, raw_accel, raw_gyro):
            v = self.core.add_sample(s.t_s, s.gyro_radps[0], s.gyro_radps[1])
            if not admitted(v):
                continue
            if v == StampVerdict.JUMP_BACK:
                self.grid.reset()
            if self.grid.due(s.t_s):
                r = self.core.result()
                if r.samples:
                    out.append(r)
        return out
