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


def detector_params(robot='sim', config=None):
    """{detector name: its parameters} (the names of DETECTORS) and the profile's `imu` section, as
    detectors.launch gives them: config (default config/detectors.yaml), then the profile's keys."""
    if config is None:
        config = os.path.join(rospkg.RosPack().get_path('badgr_drivers'), 'config', 'detectors.yaml')
    thresholds, profile = _load(config), _load(profile_path(robot))
    params = {name: dict(thresholds.get(name, {}), **profile) for name in DETECTORS}
    return params, profile.get('imu', {})
