"""detectors.launch loads the robot profile into each detector (roslaunch --dump-params, no master): the
footprint, laser pose, IMU mounting and topics of robot:=sim|jackal|FILE, and the arguments over them."""
import subprocess

import pytest
import yaml


def dump(*args):
    cmd = ['roslaunch', '--dump-params', 'badgr_drivers', 'detectors.launch', 'detector:=both'] + list(args)
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return yaml.safe_load(out.stdout)


def test_sim_profile_is_the_default():
    p = dump()
    assert p['/lidar_collision_detector/footprint_length_m'] == 0.508
    assert p['/lidar_collision_detector/laser_x_m'] == 0.12
    assert p['/lidar_collision_detector/trip_distance_m'] == 0.2  # thresholds still from detectors.yaml
    assert p['/imu_collision_detector/topics/imu'] == 'imu/data'
    assert p['/imu_collision_detector/topics/cmd_executed'] == 'cmd_vel'
    assert p['/bumpiness_labeller/imu/mounting_rpy_rad'] == [0.0, 0.0, 0.0]


def test_jackal_profile_topics():
    p = dump('robot:=jackal')
    assert p['/lidar_collision_detector/topics/scan'] == 'front/scan'
    assert p['/imu_collision_detector/topics/cmd_executed'] == 'jackal_velocity_controller/cmd_vel'


def test_own_profile_and_arguments_over_it(tmp_path):
    # A smaller robot: its footprint reaches the LIDAR detector (the Jackal's labelled 70 % of its scans
    # CLOSE); an upside-down IMU in g on imu/data_raw.
    with open('%s/small.yaml' % tmp_path, 'w') as f:
        yaml.safe_dump({'footprint_length_m': 0.3, 'footprint_width_m': 0.2, 'laser_x_m': 0.05,
                        'imu': {'mounting': 'rpy', 'mounting_rpy_rad': [3.14159, 0.0, 0.0],
                                'accel_units': 'g'},
                        'topics': {'imu': 'imu/data_raw', 'scan': 'base_scan'}}, f)
    p = dump('robot:=%s/small.yaml' % tmp_path)
    assert p['/lidar_collision_detector/footprint_length_m'] == 0.3
    assert p['/lidar_collision_detector/footprint_width_m'] == 0.2
    assert p['/lidar_collision_detector/laser_x_m'] == 0.05
    assert p['/lidar_collision_detector/topics/scan'] == 'base_scan'
    for node in ('imu_collision_detector', 'bumpiness_labeller'):
        assert p['/%s/imu/mounting_rpy_rad' % node] == [3.14159, 0.0, 0.0]
        assert p['/%s/imu/accel_units' % node] == 'g'
        assert p['/%s/topics/imu' % node] == 'imu/data_raw'
    # launch arguments win over the profile
    p = dump('robot:=%s/small.yaml' % tmp_path, 'imu_topic:=/imu/other', "imu_mounting_rpy:=[0, 0, 1.5]",
             'imu_accel_units:=mps2', 'scan_topic:=scan2')
    assert p['/imu_collision_detector/topics/imu'] == '/imu/other'
    assert p['/bumpiness_labeller/imu/mounting_rpy_rad'] == [0, 0, 1.5]
    assert p['/imu_collision_detector/imu/accel_units'] == 'mps2'
    assert p['/lidar_collision_detector/topics/scan'] == 'scan2'


@pytest.mark.parametrize('robot', ['nope', '/no/such/profile.yaml'])
def test_unknown_robot_is_an_error(robot):
    # (--dump-params exits 0 on a load error; --nodes does not)
    out = subprocess.run(['roslaunch', '--nodes', 'badgr_drivers', 'detectors.launch', 'robot:=' + robot],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    assert out.returncode != 0 and 'file does not exist' in out.stdout
