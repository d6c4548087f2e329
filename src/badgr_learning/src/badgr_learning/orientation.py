"""Orientation from ROS message fields (no rospy): the yaw of a quaternion and the tilt of base_link from
an IMU's specific force. Used by export (odometry yaw), the collector (flip check) and the scripts."""
import math

import numpy as np


def yaw_of(q):
    """Yaw [rad] of a quaternion with fields x, y, z, w (rotation about z, in [-pi, pi])."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def tilt_of(imu, mounting=None):
    """Angle [rad] between the measured specific force (gravity at rest: +z up, REP 145) and base_link's z
    axis; None near free fall (|a| < 1 m/s^2: no direction of gravity to read).
    mounting: (3x3 rotation IMU -> base_link, acceleration scale to m/s^2) from the robot profile."""
    a = imu.linear_acceleration
    return tilt_of_accel(np.array([a.x, a.y, a.z]), mounting)


def tilt_of_accel(v, mounting=None):
    """tilt_of for a specific force vector v [3] in the IMU frame (an in-process IMU sample)."""
    if mounting is not None:
        v = mounting[0].dot(v) * mounting[1]
    n = math.sqrt(v.dot(v))         # = np.linalg.norm(v) bit for bit, without its dispatch
    if n < 1.0:
        return None
    return math.acos(max(-1.0, min(1.0, v[2] / n)))
