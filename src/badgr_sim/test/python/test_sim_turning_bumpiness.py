"""The IMU bumpiness signal means terrain, not turning: straight and turning drives on flat concrete read
smooth, on bumpy grass bumpy, and the robot still follows its yaw-rate command (simulator ground truth)."""
import math

import numpy as np
import pytest

from badgr_sim import world as W
from badgr_sim.simulator import SimConfig, Simulator

# (linear m/s, angular rad/s): straight, two arcs (radius 1.6 and 0.8 m) and turning in place
COMMANDS = ((0.8, 0.0), (0.8, 0.5), (0.8, 1.0), (0.0, 1.0))
# grass_concrete: concrete for x < 0, grass for x >= 0 (y = -5 .. 5 m); a 1.6 m circle fits on either half
STARTS = {W.CONCRETE: (-6.0, 0.0), W.GRASS: (6.0, 0.0)}


def figure(terrain, cmd, seconds=5.0, skip_s=1.0):
    """The bumpiness labeller's figure, mean |(wx, wy)| of the 100 Hz IMU [rad/s], over `seconds` of `cmd`
    after the first `skip_s`; and the mean achieved yaw rate (ground truth) over the same span."""
    sim = Simulator(W.generate("grass_concrete", 0), SimConfig(camera_enabled=False, lidar_enabled=False))
    sim.reset_pose(*STARTS[terrain], 0.0)
    imu, gt = [], []
    for _ in range(int(round(seconds / sim.control_period_s))):
        r = sim.step(cmd)
        imu += r.imu
        gt += r.ground_truth
    imu = [s for s in imu if s.stamp > skip_s]
    gt = [g for g in gt if g.stamp > skip_s]
    assert all(g.terrain == terrain for g in gt), "the drive left its terrain"
    assert not any(g.flipped or g.in_contact for g in gt)
    w = np.array([math.hypot(s.angular_velocity[0], s.angular_velocity[1]) for s in imu])
    return float(w.mean()), float(np.mean([g.angular_velocity_body[2] for g in gt]))


@pytest.fixture(scope="module")
def table():
    return {(t, c): figure(t, c) for t in (W.CONCRETE, W.GRASS) for c in COMMANDS}


@pytest.mark.parametrize("cmd", COMMANDS)
def test_concrete_reads_smooth_at_every_yaw_rate(table, cmd):
    # measured (seed 0): 0.014 straight, 0.016-0.032 turning; before the fix a 1 rad/s turn read 0.26
    assert table[(W.CONCRETE, cmd)][0] < 0.05


@pytest.mark.parametrize("cmd", [c for c in COMMANDS if c[0] > 0])
def test_grass_reads_bumpy_while_driving_at_every_yaw_rate(table, cmd):
    # measured (seed 0): 0.16-0.20 rad/s; the labeller's threshold is 0.1
    g, c = table[(W.GRASS, cmd)][0], table[(W.CONCRETE, cmd)][0]
    assert g > 0.15
    assert g > 3.0 * c


def test_turning_in_place_on_grass_reads_bumpier_than_on_concrete(table):
    # the wheels cross the bumps at ~0.23 m/s (0.227 m from the centre at 1 rad/s) instead of 0.8 m/s, so
    # the grass figure is lower than driving (measured 0.09 vs 0.03 on concrete)
    g, c = table[(W.GRASS, (0.0, 1.0))][0], table[(W.CONCRETE, (0.0, 1.0))][0]
    assert g > 2.0 * c


@pytest.mark.parametrize("terrain", (W.CONCRETE, W.GRASS))
@pytest.mark.parametrize("cmd", [c for c in COMMANDS if c[1] > 0])
def test_yaw_rate_follows_the_command(table, terrain, cmd):
    # skid-steer with track_multiplier 2.2: measured 0.48-1.17 rad/s for 0.5 and 1.0 commanded
    w = table[(terrain, cmd)][1]
    assert w == pytest.approx(cmd[1], rel=0.2)
    if cmd == (0.8, 1.0):
        assert w == pytest.approx(1.0, rel=0.15)
