"""The detectors of one world run: badgr_drivers' C++ cores (through `badgr_drivers.cores`, the nodelets'
own code and call sequence), fed the simulator's samples in stamp order, with what each nodelet would
publish handed to two sinks.

`RunDetectors(detector, profile)`: `detector` lidar | imu | both as `collect.launch detector:=` (None: the
bumpiness labeller alone, as badgr_eval's model checks label an arc); the thresholds are badgr_drivers'
config/detectors.yaml, then the robot profile (footprint, laser pose, IMU mounting), merged by
badgr_drivers.params.merged as detectors.launch loads them. The bumpiness labeller always runs. Each
published message calls `on_collision(stamp_s, collision, kind)` or `on_bumpiness(stamp_s,
angular_speed_radps, bumpy)` (kind: badgr_msgs/Collision KIND_*).
"""
import numpy as np

from badgr_learning.collector.state_machine import KIND_CLOSE, KIND_NONE


def detector_thresholds(detector, config=None):
    """{section: thresholds} of what a run with ``detector`` runs (its collision detector(s) and the
    bumpiness labeller), from ``config`` (default badgr_drivers' config/detectors.yaml): what a file
    records as the thresholds it was labelled with."""
    from badgr_drivers.params import thresholds
    config = config if config is not None else thresholds()
    names = {'lidar': ['lidar_collision_detector'], 'imu': ['imu_collision_detector'],
             'both': ['lidar_collision_detector', 'imu_collision_detector']}[detector]
    return {n: dict(config[n]) for n in names + ['bumpiness_labeller']}


class RunDetectors:
    """The collision detector(s) and the bumpiness labeller of one run (see the module docstring)."""

    def __init__(self, detector, profile, on_collision, on_bumpiness, config=None):
        """``config``: {detector name: thresholds} (default badgr_drivers' config/detectors.yaml)."""
        from badgr_drivers import cores
        from badgr_drivers.params import merged, thresholds
        params = merged(config if config is not None else thresholds(), profile)
        self.on_collision, self.on_bumpiness = on_collision, on_bumpiness
        self.lidar = cores.LidarCollisionEvents(params['lidar_collision_detector']) \
            if detector in ('lidar', 'both') else None
        self.imu = cores.ImuCollisionEvents(params['imu_collision_detector'], profile['imu']) \
            if detector in ('imu', 'both') else None
        self.bump = cores.BumpinessEvents(params['bumpiness_labeller'], profile['imu'])
        self._scan_geometry = None

    def set_scan_geometry(self, angle_min_rad, angle_increment_rad, range_min_m, range_max_m):
        """The LaserScan fields of the simulator's LIDAR (constant for a run)."""
        self._scan_geometry = (float(angle_min_rad), float(angle_increment_rad), float(range_min_m),
                               float(range_max_m))

    def imu_sample(self, t, accel, gyro):
        """imu/data: specific force [m/s^2] and angular velocity [rad/s] in the IMU frame, stamped t [s]."""
        if self.imu is not None:
            for r in self.imu.add_imu(t, accel, gyro):
                self.on_collision(r.stamp_s, bool(r.collision), int(r.kind))
        for r in self.bump.add_imu(t, accel, gyro):
            self.on_bumpiness(r.newest_stamp_s, float(r.angular_speed_radps), bool(r.bumpy))

    def command(self, t, linear_mps):
        """cmd_vel (what the base executes in sim) received at t [s]."""
        if self.imu is not None:
            self.imu.add_command(t, linear_mps)

    def odometry(self, t, linear_mps):
        """odometry/filtered forward speed [m/s] stamped t [s]."""
        if self.imu is not None:
            self.imu.add_odometry(t, linear_mps)

    def scan(self, t, ranges):
        """One LaserScan's ranges (float32 [beams], +inf: no return) stamped t [s]: one message per usable
        scan, kind CLOSE on a collision."""
        if self.lidar is None:
            return
        r = self.lidar.add_scan(*self._scan_geometry, np.asarray(ranges, np.float32))
        if r is not None:
            self.on_collision(t, bool(r.collision), KIND_CLOSE if r.collision else KIND_NONE)
