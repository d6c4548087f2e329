"""The sensor classes of badgr_sim.sensors on their own (no MuJoCo model), against hand arithmetic."""
import math

import numpy as np
import pytest

from badgr_sim import geo
from badgr_sim import model as M
from badgr_sim import sensors as S
from badgr_sim.simulator import SimConfig


def test_wheel_odometry_integrates_a_constant_arc_exactly():
    # No calibration error, no noise: 0.8 m/s at 0.5 rad/s for 2 s on a circle of radius 1.6 m.
    c = SimConfig(wheel_scale_error=0.0, wheel_speed_noise=0.0)
    odo = S.WheelOdometry(c, np.random.default_rng(0), period_s=0.02)
    v, w = 0.8, 0.5
    wheels = np.full(4, v / M.WHEEL_R)
    for k in range(100):
        s = odo.read(wheels, w, 0.02 * (k + 1))
    t = 2.0
    r = v / w
    assert s.v == pytest.approx(v)
    assert s.w == w
    # midpoint heading per step: each step's chord has the true direction and a length (w dt)^2 / 24 short
    assert s.x == pytest.approx(r * math.sin(w * t), abs=1e-4)
    assert s.y == pytest.approx(r * (1 - math.cos(w * t)), abs=1e-4)
    assert s.yaw == pytest.approx(w * t, abs=1e-12)


def test_wheel_calibration_error_scales_the_speed_once_per_run():
    c = SimConfig(wheel_scale_error=0.02, wheel_speed_noise=0.0)
    odo = S.WheelOdometry(c, np.random.default_rng(3), period_s=0.02)
    speeds = {odo.read(np.full(4, 1.0 / M.WHEEL_R), 0.0, 0.02 * k).v for k in range(5)}
    assert len(speeds) == 1 and speeds.pop() == pytest.approx(odo.wheel_scale)
    assert odo.wheel_scale != 1.0


def test_gps_bias_wanders_with_the_configured_spread_and_is_constant_without_tau():
    ltp = geo.LocalTangentPlane(37.9, -122.3)
    c = SimConfig(gps_bias_m=1.0, gps_bias_tau_s=60.0, gps_noise_m=0.0)
    gps = S.Gps(c, ltp, np.random.default_rng(1), period_s=1.0)
    biases = []
    for k in range(20000):
        s = gps.read(np.array([5.0, -3.0, 0.0]), float(k))
        e, n, _ = ltp.to_enu(s.latitude_deg, s.longitude_deg, s.altitude_m)
        biases.append((e - 5.0, n + 3.0))
    b = np.array(biases)
    np.testing.assert_allclose(b[-1], gps.bias, atol=1e-6)      # the fix is the position plus the bias
    # a first-order Gauss-Markov process keeps its stationary spread (about 330 correlation times here)
    assert b.std(axis=0) == pytest.approx([1.0, 1.0], rel=0.15)
    lag1 = np.corrcoef(b[:-1, 0], b[1:, 0])[0, 1]
    assert lag1 == pytest.approx(math.exp(-1.0 / 60.0), abs=0.01)
    assert s.variance_m2 == pytest.approx(1.0)
    fixed = S.Gps(SimConfig(gps_bias_m=1.0, gps_bias_tau_s=0.0, gps_noise_m=0.0), ltp,
                  np.random.default_rng(1), period_s=1.0)
    b0 = fixed.bias.copy()
    for k in range(10):
        fixed.read(np.zeros(3), float(k))
    np.testing.assert_array_equal(fixed.bias, b0)


def test_compass_heading_is_wrapped_and_carries_its_bias():
    c = SimConfig(compass_bias_rad=0.02, compass_noise_rad=0.0)
    comp = S.Compass(c, np.random.default_rng(2))
    yaw = math.pi - 0.001                                        # just below +pi: a positive bias wraps it
    q = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    h = comp.read(q, 0.0).heading_rad
    assert -math.pi < h <= math.pi
    assert S.wrap_angle(h - yaw - comp.bias) == pytest.approx(0.0, abs=1e-12)


def test_wrap_angle_and_quat_yaw():
    assert S.wrap_angle(math.pi) == pytest.approx(math.pi)
    assert S.wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert S.wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    for yaw in (-3.0, -1.0, 0.0, 0.7, 3.1):
        assert S.quat_yaw((math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))) == pytest.approx(yaw)
