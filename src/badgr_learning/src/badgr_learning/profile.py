"""Robot profiles (badgr_drivers/config/robots/<robot>.yaml): reading and checking them outside ROS.

A profile is the one source of everything robot-specific (topics, footprint, laser and camera pose, IMU
mounting and units, action limits, nominal rates); see badgr_drivers/config/robots/generic.yaml for every
key. Launch files load it into each node's private namespace; export reads the file (`--robot
sim|jackal|FILE`). `action_limits` reads a profile's action limits; `default_action_limits` are
DEFAULT_ROBOT's, the limits of a random walk or a training config that names none.
"""

import functools
import math
import os

# Top-level keys of a profile and the type each must have; nested sections list their own keys.
TOP_KEYS = {
    'name': str, 'simulated': bool, 'base_frame': str,
    'footprint_length_m': float, 'footprint_width_m': float,
    'laser_x_m': float, 'laser_y_m': float, 'laser_yaw_rad': float,
    'linear_min_mps': float, 'linear_max_mps': float, 'angular_min_radps': float, 'angular_max_radps': float,
    'camera': dict, 'imu': dict, 'topics': dict, 'rates_hz': dict,
}
SECTION_KEYS = {
    'camera': {'x_m': float, 'y_m': float, 'z_m': float, 'pitch_rad': float},
    'imu': {'mounting': str, 'mounting_rpy_rad': list, 'accel_units': str, 'gravity_check_s': float},
    'topics': {k: str for k in ('image', 'camera_info', 'scan', 'imu', 'odometry', 'cmd_vel', 'cmd_executed',
                                'gps', 'heading')},
    'rates_hz': {k: float for k in ('image', 'scan', 'imu', 'odometry', 'gps', 'heading')},
}
NAMED = ('sim', 'jackal', 'generic')
# The robot whose profile gives the action limits wherever no robot or model names them (a random walk, a
# training config or a dataset window built without limits).
DEFAULT_ROBOT = 'sim'
# (lower, upper) limit keys of the two actions, in the model's action order (linear, angular).
LIMIT_KEYS = (('linear_min_mps', 'angular_min_radps'), ('linear_max_mps', 'angular_max_radps'))
# Profile topics -> export's logical streams (the events and the collector status are the stack's own).
EXPORT_STREAMS = {'image': 'image', 'cmd_vel': 'cmd_vel', 'odometry': 'odometry', 'gps': 'gps',
                  'heading': 'heading'}


class ProfileError(ValueError):
    """A profile that cannot be used: one line naming the file and the key."""


def profile_dir():
    """badgr_drivers/config/robots, from the ROS package path (rospkg) or the source tree beside this one."""
    try:
        import rospkg
        return os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'config', 'robots')
    except Exception:  # no ROS environment: the source tree layout
        here = os.path.dirname(os.path.abspath(__file__))
        return os.path.normpath(os.path.join(here, '..', '..', '..', 'badgr_drivers', 'config', 'robots'))


def profile_path(robot):
    """sim | jackal | generic -> badgr_drivers/config/robots/<robot>.yaml; anything else is a path."""
    return os.path.join(profile_dir(), robot + '.yaml') if robot in NAMED else robot


def _check_type(where, v, typ):
    if typ is float:
        ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
    else:
        ok = isinstance(v, typ)
    if not ok:
        what = {float: 'a number', str: 'a string', bool: 'true or false', dict: 'a mapping', list: 'a list'}
        raise ProfileError('%s must be %s, got %r' % (where, what[typ], v))


def validate_profile(d, source='profile'):
    """Type and value checks; raises ProfileError naming the key. Returns d."""
    if not isinstance(d, dict):
        raise ProfileError('%s: a profile is a YAML mapping, got %s' % (source, type(d).__name__))
    for k, v in d.items():
        if k not in TOP_KEYS:
            raise ProfileError('%s: unknown key %r (known: %s)' % (source, k, ', '.join(sorted(TOP_KEYS))))
        _check_type('%s: %s' % (source, k), v, TOP_KEYS[k])
        if k in SECTION_KEYS:
            for sk, sv in v.items():
                if sk not in SECTION_KEYS[k]:
                    raise ProfileError('%s: unknown key %s/%s (known: %s)' % (
                        source, k, sk, ', '.join(sorted(SECTION_KEYS[k]))))
                _check_type('%s: %s/%s' % (source, k, sk), sv, SECTION_KEYS[k][sk])
    imu = d.get('imu', {})
    if imu.get('mounting', 'rpy') not in ('rpy', 'tf'):
        raise ProfileError("%s: imu/mounting must be 'rpy' or 'tf', got %r" % (source, imu['mounting']))
    if imu.get('accel_units', 'mps2') not in ('mps2', 'g'):
        raise ProfileError("%s: imu/accel_units must be 'mps2' or 'g', got %r" % (source, imu['accel_units']))
    rpy = imu.get('mounting_rpy_rad', [0.0, 0.0, 0.0])
    if len(rpy) != 3 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in rpy):
        raise ProfileError('%s: imu/mounting_rpy_rad must be [roll, pitch, yaw] in rad, got %r'
                           % (source, rpy))
    for k in ('footprint_length_m', 'footprint_width_m'):
        if k in d and not d[k] > 0:
            raise ProfileError('%s: %s must be > 0, got %r' % (source, k, d[k]))
    if d.get('linear_min_mps', 0) > d.get('linear_max_mps', 1e9) or \
            d.get('angular_min_radps', 0) > d.get('angular_max_radps', 1e9):
        raise ProfileError('%s: action limits: min above max' % source)
    for k, v in d.get('rates_hz', {}).items():
        if not v > 0:
            raise ProfileError('%s: rates_hz/%s must be > 0, got %r' % (source, k, v))
    return d


def load_profile(robot):
    """Read and check a profile by name (sim, jackal, generic) or path; raises ProfileError."""
    import yaml
    path = profile_path(robot)
    if not os.path.isfile(path):
        raise ProfileError('robot profile %r: no such file %s (names: %s, or a path)'
                           % (robot, path, ', '.join(NAMED)))
    try:
        with open(path) as f:
            d = yaml.safe_load(f) or {}
    except yaml.YAMLError as e:
        raise ProfileError('robot profile %s: not valid YAML: %s' % (path, str(e).replace('\n', ' ')))
    return validate_profile(d, os.path.basename(path))


def action_limits(profile):
    """((linear_min, angular_min), (linear_max, angular_max)) of a profile [m/s, rad/s]; ProfileError
    naming a missing key."""
    missing = [k for keys in LIMIT_KEYS for k in keys if k not in profile]
    if missing:
        raise ProfileError('profile %s: no action limit%s %s' % (
            profile.get('name', '?'), 's' if len(missing) > 1 else '', ', '.join(missing)))
    return tuple(tuple(float(profile[k]) for k in keys) for keys in LIMIT_KEYS)


@functools.lru_cache(maxsize=None)
def default_action_limits():
    """The action limits of DEFAULT_ROBOT's profile: (low, high), each (linear [m/s], angular [rad/s])."""
    return action_limits(load_profile(DEFAULT_ROBOT))


def imu_mounting(imu):
    """(3x3 rotation IMU frame -> base_link, acceleration scale to m/s^2) of a profile's imu section:
    R = Rz(yaw) Ry(pitch) Rx(roll), like the detectors. mounting: tf is not read here (needs tf2)."""
    import numpy as np
    if imu.get('mounting', 'rpy') != 'rpy':
        raise ProfileError('imu/mounting %r: the collector\'s flip check needs imu/mounting_rpy_rad (rpy); '
                           'give the IMU orientation there, or set flip_tilt_rad: 0' % imu.get('mounting'))
    r, p, y = imu.get('mounting_rpy_rad', [0.0, 0.0, 0.0])
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    scale = 9.80665 if imu.get('accel_units', 'mps2') == 'g' else 1.0
    return rz.dot(ry).dot(rx), scale


def export_topics(profile):
    """The profile's topic names for export's streams: {stream: topic}."""
    t = profile.get('topics', {})
    return {stream: t[k] for k, stream in EXPORT_STREAMS.items() if k in t}
