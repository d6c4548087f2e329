"""Each detector's private ROS parameters as launch/detectors.launch loads them, for the in-process
detectors of badgr_drivers.cores: the thresholds (config/detectors.yaml, one section per detector), then the
robot profile (config/robots/<robot>.yaml or a path) over them (detectors.launch's `override`: not read)."""
import os

import rospkg
import yaml

DETECTORS = ('lidar_collision_detector', 'imu_collision_detector', 'bumpiness_labeller')


def _load(path):
    with open(path) as f:
        return yaml.safe_load(f) or {}


def profile_path(robot='sim'):
    """config/robots/<robot>.yaml for sim | jackal | generic, else robot itself (a profile YAML's path)."""
    if robot in ('sim', 'jackal', 'generic'):
        return os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'config', 'robots', robot + '.yaml')
    return robot


def thresholds(config=None):
    """{detector name: its thresholds}: config/detectors.yaml (or the YAML at ``config``)."""
    if config is None:
        config = os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'config', 'detectors.yaml')
    return _load(config)


def merged(thresholds_by_detector, profile):
    """{detector name: its parameters}: each detector's thresholds, then the profile's keys over them (the
    order detectors.launch loads them in). The one merge rule: the in-process generator uses it too."""
    return {name: dict(thresholds_by_detector.get(name, {}), **profile) for name in DETECTORS}


def detector_params(robot='sim', config=None):
    """{detector name: its parameters} (the names of DETECTORS) and the profile's `imu` section, as
    detectors.launch gives them: config (default config/detectors.yaml), then the profile's keys."""
    profile = _load(profile_path(robot))
    return merged(thresholds(config), profile), profile.get('imu', {})
