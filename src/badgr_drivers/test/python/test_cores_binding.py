"""badgr_drivers.cores without ROS: configs from the ROS parameters, the stamp guard, the three cores and
the shells' call sequence (publish grid, gravity check hold-back, command dating), with hand arithmetic."""
import math

import pytest

from badgr_drivers import cores

G = (0.0, 0.0, 9.81)  # at rest, upright: specific force +z
STILL = (0.0, 0.0, 0.0)


def test_config_reads_the_shells_keys_over_the_defaults_and_ignores_the_rest():
    c = cores.LidarCollisionConfig.from_dict({'trip_distance_m': 1, 'topics': {'scan': 'x'}, 'name': 'sim'})
    assert c.trip_distance_m == 1.0  # an int for a double, as loadParam<double>
    assert c.min_cluster_beams == 3  # the default
    # the profile's laser_x_m is read after the old laser_offset_x_m: the new name wins
    c = cores.LidarCollisionConfig.from_dict({'laser_offset_x_m': 0.1, 'laser_x_m': 0.3})
    assert c.laser_offset_x_m == 0.3
    assert cores.BumpinessConfig.from_dict(cores.BumpinessConfig().to_dict()).to_dict() == \
        cores.BumpinessConfig().to_dict()


def test_config_type_and_range_errors_as_the_shells_give_them():
    with pytest.raises(TypeError, match='parameter min_samples has the wrong type'):
        cores.BumpinessConfig.from_dict({'min_samples': 5.0})
    with pytest.raises(TypeError, match='parameter window_s is not a number'):
        cores.BumpinessConfig.from_dict({'window_s': True})
    with pytest.raises(ValueError) as e:
        cores.BumpinessConfig.from_dict({'window_s': 0})
    assert str(e.value) == 'BumpinessConfig: window_s must be in (0, 60], got 0'
    bad = cores.ImuCollisionConfig()
    bad.quiet_gyro_radps, bad.moving_gyro_radps = 0.2, 0.1
    assert bad.validate().startswith(
        'moving_gyro_radps (0.1) must be 0 (no drop required) or >= quiet_gyro_radps (0.2)')
    with pytest.raises(ValueError):
        cores.ImuCollision(bad)
    with pytest.raises(ValueError, match='publish_rate_hz must be in'):
        cores.PublishGrid(0.0)
    with pytest.raises(ValueError, match="imu/accel_units must be 'mps2' or 'g', got 'ft'"):
        cores.imu_conditioner({'accel_units': 'ft'})


def test_stamp_guard_verdicts():
    g = cores.StampGuard(jump_back_s=1.0)
    assert g.check(10.0) == cores.StampVerdict.ACCEPT
    assert g.check(9.5) == cores.StampVerdict.OUT_OF_ORDER  # 0.5 s back < 1 s: dropped
    assert g.check(9.0) == cores.StampVerdict.JUMP_BACK     # 1.0 s back: reset, newest 9.0
    assert g.newest == 9.0
    assert g.check(float('nan')) == cores.StampVerdict.NOT_FINITE
    assert cores.admitted(cores.StampVerdict.JUMP_BACK)
    assert not cores.admitted(cores.StampVerdict.OUT_OF_ORDER)


def test_lidar_core_ring_inside_the_footprint():
    core = cores.LidarCollision(cores.LidarCollisionConfig())
    n = 360
    # every beam 0.2 m from the laser (x 0.12): ahead x 0.32, 0.066 m beyond the 0.254 m front edge (< trip
    # 0.2); behind x -0.08 and sideways |y| 0.2 < 0.215 are inside: 360 hits, one ring cluster
    r = core.process(-math.pi, 2 * math.pi / n, 0.1, 30.0, [0.2] * n)
    assert r.usable and r.collision and r.hit_beams == n and r.largest_cluster_beams == n
    r = core.process(-math.pi, 2 * math.pi / n, 0.1, 30.0, [float('nan')] * n)
    assert not r.usable and r.issues & cores.LIDAR_ISSUE_NO_VALID_BEAM
    assert cores.LidarCollisionEvents({}).add_scan(-math.pi, 2 * math.pi / n, 0.1, 30.0, [float('nan')] * n) \
        is None


def test_bumpiness_core_mean_rate():
    core = cores.Bumpiness(cores.BumpinessConfig())
    for i in range(4):
        core.add_sample(0.005 + 0.01 * i, 0.3, 0.4)
    # |(0.3, 0.4)| = 0.5 rad/s > 0.1, but 4 samples < min_samples 5
    r = core.result()
    assert r.samples == 4 and not r.bumpy and r.angular_speed_radps == pytest.approx(0.5)
    core.add_sample(0.045, 0.3, 0.4)
    assert core.result().bumpy


def test_imu_events_publish_at_20_hz_of_imu_time():
    ev = cores.ImuCollisionEvents({}, {'gravity_check_s': 0.0})  # no start-up check
    msgs = []
    for i in range(100):  # 100 Hz, stamps 0.005 .. 0.995 s, between the 0.05 s boundaries
        msgs += ev.add_imu(0.005 + 0.01 * i, G, STILL)
    # the first sample, then the first one past each boundary 0.05 .. 0.95: 1 + 19 = 20
    assert len(msgs) == 20
    assert [round(m.stamp_s, 3) for m in msgs[:3]] == [0.005, 0.055, 0.105]
    assert all(m.kind == cores.ImuEventKind.NONE for m in msgs)


def test_events_wait_for_the_gravity_check_then_release_the_window():
    ev = cores.BumpinessEvents({}, {'gravity_check_s': 1.0})
    n = [len(ev.add_imu(0.005 + 0.01 * i, G, (0.3, 0.4, 0.0))) for i in range(110)]
    # held until the samples span 1 s: t - 0.005 >= 1.0, in doubles (1.005 - 0.005 is 0.9999999999999999)
    # first at the 102nd sample, t 1.015; then 102 samples at once, published at 0.005, 0.055, ..., 1.005:
    # 21 messages; the next at the first sample past 1.05 (t 1.055, the 106th)
    assert [(i, k) for i, k in enumerate(n) if k] == [(101, 21), (105, 1)]
    bad = cores.BumpinessEvents({}, {'gravity_check_s': 1.0, 'mounting_rpy_rad': [math.pi, 0.0, 0.0]})
    # upside down: gravity along -z of base_link, the check fails and nothing is ever labelled
    assert sum(len(bad.add_imu(0.005 + 0.01 * i, G, STILL)) for i in range(200)) == 0
    assert bad.conditioner.verdict == cores.GravityVerdict.FAILED


def test_command_dated_no_earlier_than_the_newest_imu_sample():
    ev = cores.ImuCollisionEvents({}, {'gravity_check_s': 0.0})
    for i in range(100):
        ev.add_imu(0.005 + 0.01 * i, G, STILL)
    assert ev.add_command(-10.0, 1.0)  # dated 0.995 (the newest sample), not -10
    ev.add_imu(1.005, G, STILL)
    # 1.005 - 0.995 = 0.01 s old < cmd_timeout_s 1.0: in force (dated -10 it would have timed out: 0)
    assert ev.core.result.commanded_speed_mps == 1.0
    assert not ev.add_odometry(1.0, float('nan'))


def test_detector_params_as_detectors_launch_loads_them():
    from badgr_drivers.params import detector_params
    params, imu = detector_params('sim')
    lidar = params['lidar_collision_detector']
    assert lidar['trip_distance_m'] == 0.2 and lidar['laser_x_m'] == 0.12  # thresholds, then the profile
    assert params['imu_collision_detector']['publish_rate_hz'] == 20.0
    assert imu['gravity_check_s'] == 1.0
    assert cores.LidarCollisionConfig.from_dict(lidar).laser_offset_x_m == 0.12
