"""Separate random streams: the world comes from the world seed only, the sensor noise from the noise seed
(SimConfig.seed) only, one stream per sensor."""
import numpy as np

from badgr_sim import world as W
from badgr_sim.simulator import SimConfig, Simulator


def run(world, seconds=1.0, **kw):
    kw.setdefault("camera_enabled", False)
    sim = Simulator(world, SimConfig(**kw))
    out = {"imu": [], "gps": [], "compass": [], "odom": [], "scan": []}
    for _ in range(int(round(seconds / sim.control_period_s))):
        r = sim.step((0.8, 0.4))
        for k in out:
            out[k] += getattr(r, k)
    return sim, out


def gyro(r):
    return np.array([s.angular_velocity for s in r["imu"]])


def test_noise_seed_changes_noise_not_the_world():
    world = W.generate("offroad", 3)
    a, ra = run(world, seed=1)
    b, rb = run(world, seed=2)
    # identical geometry: terrain classes, heightfield, every geom's placement and size, tufts
    np.testing.assert_array_equal(a.terrain, b.terrain)
    np.testing.assert_array_equal(a.heights, b.heights)
    np.testing.assert_array_equal(a.model.hfield_data, b.model.hfield_data)
    np.testing.assert_array_equal(a.model.geom_pos, b.model.geom_pos)
    np.testing.assert_array_equal(a.model.geom_size, b.model.geom_size)
    np.testing.assert_array_equal(a.model.tex_data, b.model.tex_data)
    # different sensor noise (gyro white noise 0.005 rad/s plus a per-run bias)
    assert np.abs(gyro(ra) - gyro(rb)).mean() > 1e-3
    assert ra["gps"][0].latitude_deg != rb["gps"][0].latitude_deg
    # and the same noise seed gives the same noise
    _, rc = run(world, seed=1)
    np.testing.assert_array_equal(gyro(ra), gyro(rc))


def test_world_seed_changes_the_world():
    a = Simulator(W.generate("offroad", 3), SimConfig(camera_enabled=False, seed=1))
    b = Simulator(W.generate("offroad", 4), SimConfig(camera_enabled=False, seed=1))
    assert a.heights.shape == b.heights.shape and not np.array_equal(a.heights, b.heights)


def test_turning_one_sensor_off_leaves_the_others_noise_alone():
    world = W.generate("grass_concrete", 0)
    _, on = run(world, seed=5)
    _, off = run(world, seed=5, lidar_enabled=False)
    assert len(on["scan"]) == 10 and not off["scan"]
    np.testing.assert_array_equal(gyro(on), gyro(off))
    np.testing.assert_array_equal([s.linear_acceleration for s in on["imu"]],
                                  [s.linear_acceleration for s in off["imu"]])
    assert [g.latitude_deg for g in on["gps"]] == [g.latitude_deg for g in off["gps"]]
    assert [c.heading_rad for c in on["compass"]] == [c.heading_rad for c in off["compass"]]
    assert [o.v for o in on["odom"]] == [o.v for o in off["odom"]]
    # a slower GPS draws less often: the IMU noise is still the same
    _, slow_gps = run(world, seed=5, gps_rate_hz=1.0)
    np.testing.assert_array_equal(gyro(on), gyro(slow_gps))
