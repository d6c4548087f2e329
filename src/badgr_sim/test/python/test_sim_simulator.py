"""The simulated Jackal stepped directly (no ROS): terrain signals, collisions, tall and thick grass,
cmd_vel timeout, acceleration limits, odometry drift, GPS/compass, determinism, config errors."""
import math

import numpy as np
import pytest

from badgr_sim import world as W
from badgr_sim.simulator import ConfigError, SimConfig, Simulator


def make(kind, **kw):
    kw.setdefault("camera_enabled", False)
    return Simulator(W.generate(kind, 0), SimConfig(**kw))


def drive(sim, cmd, seconds):
    """Step `seconds` of sim time; returns the concatenated Readings lists."""
    out = {"imu": [], "odom": [], "scan": [], "ground_truth": [], "gps": [], "compass": [], "image": []}
    for _ in range(int(round(seconds / sim.control_period_s))):
        r = sim.step(cmd)
        for k in out:
            out[k] += getattr(r, k)
    return out


def roll_pitch_rate(imu):
    return np.array([math.hypot(s.angular_velocity[0], s.angular_velocity[1]) for s in imu])


def test_grass_is_clearly_bumpier_than_concrete():
    # grass_concrete: concrete for x < 0, grass for x >= 0. 4 s at 1 m/s on each, skipping the first 1 s.
    sim = make("grass_concrete")
    sim.reset_pose(-10.0, 0.0, 0.0)
    concrete = drive(sim, (1.0, 0.0), 5.0)
    assert all(g.terrain == W.CONCRETE for g in concrete["ground_truth"])
    sim.reset_pose(2.0, 0.0, 0.0)
    grass = drive(sim, (1.0, 0.0), 5.0)
    assert all(g.terrain == W.GRASS for g in grass["ground_truth"][50:])
    c = roll_pitch_rate(concrete["imu"][100:]).mean()
    g = roll_pitch_rate(grass["imu"][100:]).mean()
    # measured (seed 0): concrete ~0.02 rad/s, grass ~0.25 rad/s; demand at least a 5x margin
    assert c < 0.05
    assert g > 0.15
    assert g > 5.0 * c
    # 1 s windows (100 samples) never overlap: the bumpiest concrete second is below the smoothest grass
    # second
    cw = roll_pitch_rate(concrete["imu"][100:]).reshape(-1, 100).mean(1)
    gw = roll_pitch_rate(grass["imu"][100:]).reshape(-1, 100).mean(1)
    assert cw.max() < gw.min()


def test_head_on_wall_collision_signature():
    # wall world: near face at x = 3.0 m; chassis front 0.254 m ahead of base_link -> contact at x = 2.746 m
    sim = make("wall")
    r = drive(sim, (1.0, 0.0), 5.0)
    gt = r["ground_truth"]
    first = next(i for i, g in enumerate(gt) if g.in_contact)
    assert gt[first].contact_geom == "wall"
    # 2.746 m at 1 m/s after the 0.33 s ramp (3 m/s^2): contact at about 0.17 + 2.746 = 2.9 s
    assert 2.7 < gt[first].stamp < 3.2
    assert max(g.position[0] for g in gt) < 2.746 + 0.05           # it does not climb or push through
    assert not any(g.flipped for g in gt)
    after = [g for g in gt if g.stamp > gt[first].stamp + 0.3]
    assert all(g.in_contact for g in after[::5])
    assert np.mean([abs(g.linear_velocity_body[0]) for g in after]) < 0.05      # body speed ~0
    odom_after = [o for o in r["odom"] if o.stamp > gt[first].stamp + 0.3]
    assert np.mean([o.v for o in odom_after]) > 0.4                               # wheels still turn
    # the impact: forward specific force drops sharply (a deceleration far beyond the 3 m/s^2 drive limit)
    ax = np.array([s.linear_acceleration[0] for s in r["imu"]])
    t = np.array([s.stamp for s in r["imu"]])
    near = (t > gt[first].stamp - 0.1) & (t < gt[first].stamp + 0.2)
    assert ax[near].min() < -10.0
    assert ax[(t > 1.0) & (t < gt[first].stamp - 0.2)].min() > -3.0


def test_lidar_sees_tall_grass_and_robot_passes_through():
    # tall_grass world: band x = 3 .. 4 m; laser 0.12 m ahead of base_link -> first tufts at ~2.9 m range
    sim = make("tall_grass")
    sim.step((0.0, 0.0))
    ranges = sim.scan()
    n = sim.config.lidar_beams
    front = ranges[n // 2 - 10:n // 2 + 11]          # beam n/2 looks along +x (angle_min = -pi)
    assert 2.6 < float(np.min(front)) < 3.05
    assert np.isinf(ranges[0]) or ranges[0] > 5.0      # behind: open concrete up to the perimeter at 8 m
    r = drive(sim, (1.0, 0.0), 6.5)
    gt = r["ground_truth"]
    assert gt[-1].position[0] > 5.0                    # drove through the band
    assert not any(g.in_contact for g in gt)
    assert any(g.terrain == W.TALL_GRASS for g in gt)
    assert abs(gt[-1].linear_velocity_body[0] - 1.0) < 0.1


def test_thick_grass_stalls_and_backing_out_works():
    # thick_grass world: patch from x = 2.0 m; resistance ramps to full 0.4 m inside
    sim = make("thick_grass")
    r = drive(sim, (1.0, 0.0), 6.0)
    gt = r["ground_truth"]
    x_end = gt[-1].position[0]
    assert 1.75 < x_end < 2.6                          # front edge (x + 0.254) at most ~0.85 m into it
    late = [g for g in gt if g.stamp > 4.0]
    assert np.mean([g.linear_velocity_body[0] for g in late]) < 0.03
    assert np.mean([o.v for o in r["odom"] if o.stamp > 4.0]) < 0.05     # wheels stalled, command 1 m/s
    assert not any(g.in_contact for g in gt)           # not an obstacle
    back = drive(sim, (-0.5, 0.0), 2.0)["ground_truth"]
    assert back[-1].position[0] < x_end - 0.6          # free to back out along its own track


def test_cmd_vel_timeout_stops_the_robot():
    sim = make("empty")
    drive(sim, (1.0, 0.0), 2.0)
    late = drive(sim, None, 0.4)["ground_truth"]       # no new command: still within 0.5 s
    assert late[-1].linear_velocity_body[0] > 0.9
    stop = drive(sim, None, 0.8)["ground_truth"]       # timeout at 0.5 s, then 1 m/s / 3 m/s^2 = 0.33 s ramp
    assert abs(stop[-1].linear_velocity_body[0]) < 0.05
    assert not sim.cmd_active


def test_acceleration_and_speed_limits():
    sim = make("empty")
    gt = drive(sim, (5.0, 0.0), 0.2)["ground_truth"]
    # ramp 3 m/s^2: after 0.2 s the setpoint is 0.6 m/s (+0.1 for the wheel servo's transient); without the
    # limit, traction (mu g = 9.8 m/s^2) would allow ~2 m/s by then
    assert 0.4 < gt[-1].linear_velocity_body[0] < 0.7
    gt = drive(sim, (5.0, 0.0), 2.0)["ground_truth"]
    assert gt[-1].linear_velocity_body[0] == pytest.approx(2.0, abs=0.1)   # clipped to max_linear_mps


def test_turning_follows_the_command():
    sim = make("empty")
    gt = drive(sim, (1.0, 1.0), 3.0)["ground_truth"]
    w = np.mean([g.angular_velocity_body[2] for g in gt[50:]])
    assert 0.8 < w < 1.3
    gt = drive(sim, (0.0, -1.0), 3.0)["ground_truth"]
    w = np.mean([g.angular_velocity_body[2] for g in gt[50:]])
    assert -1.3 < w < -0.8


def test_odometry_drifts_but_tracks_the_truth():
    sim = make("empty")
    cmds = [(1.0, 0.5), (1.0, -0.5), (0.8, 0.0)]
    odom, gt = [], []
    for c in cmds * 2:
        r = drive(sim, c, 2.0)
        odom += r["odom"]
        gt += r["ground_truth"]
    # odom starts at the start pose (0, 0, 0) of the empty world, so frames coincide except for drift
    o, g = odom[-1], gt[-1]
    err = math.hypot(o.x - g.position[0], o.y - g.position[1])
    dist = sum(abs(s.v) * 0.02 for s in odom)
    assert 0.005 < err < 0.1 * dist                    # not ground truth, but within 10 % of the distance
    assert abs(o.v - g.linear_velocity_body[0]) < 0.15


def test_gps_and_compass():
    sim = make("empty", gps_rate_hz=10.0)
    r = drive(sim, (0.0, 0.0), 20.0)
    east = []
    north = []
    for s in r["gps"]:
        e, n, _ = sim.ltp.to_enu(s.latitude_deg, s.longitude_deg)
        east.append(e)
        north.append(n)
    spread = np.hypot(np.array(east), np.array(north))
    assert 0.1 < np.median(spread) < 5.0               # metre-level, not exact, not absurd
    h = np.array([c.heading_rad for c in r["compass"]])
    assert abs(np.mean(h)) < 0.15                      # facing east: heading 0 (ENU)
    sim.reset_pose(0.0, 0.0, math.pi / 2)
    h = np.array([c.heading_rad for c in drive(sim, None, 1.0)["compass"]])
    assert abs(np.mean(h) - math.pi / 2) < 0.15        # facing north: +pi/2 (counter-clockwise)


def test_deterministic_for_a_seed():
    def run(seed):
        sim = Simulator(W.generate("grass_concrete", 0), SimConfig(seed=seed, camera_enabled=False))
        r = drive(sim, (1.0, 0.3), 3.0)
        gyro = np.array([s.angular_velocity for s in r["imu"]])
        return gyro, r["ground_truth"][-1].position, r["scan"][-1].ranges
    a, b, c = run(1), run(1), run(2)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    np.testing.assert_array_equal(a[2], b[2])
    assert not np.array_equal(a[0], c[0])


def test_sensor_rates_per_sim_second():
    sim = make("empty")
    r = drive(sim, (0.5, 0.0), 2.0)
    # defaults: IMU 100, odom 50, ground truth 50, LIDAR 10, GPS 5, compass 10 Hz -> counts over 2 s
    assert len(r["imu"]) == 200 and len(r["odom"]) == 100 and len(r["ground_truth"]) == 100
    assert len(r["scan"]) == 20 and len(r["gps"]) == 10 and len(r["compass"]) == 20
    assert r["scan"][0].ranges.dtype == np.float32 and r["scan"][0].ranges.size == 360


def test_camera_sees_grass_greener_than_concrete():
    sim = Simulator(W.generate("grass_concrete", 0), SimConfig(camera_width=64, camera_height=48))
    try:
        sim.reset_pose(-6.0, 0.0, math.pi)             # looking west over concrete
        sim.step((0.0, 0.0))
        concrete = sim.render().astype(float)
        sim.reset_pose(6.0, 0.0, 0.0)                  # looking east over grass
        sim.step((0.0, 0.0))
        grass = sim.render().astype(float)
    finally:
        sim.close()
    assert concrete.shape == (48, 64, 3)
    low = slice(30, 48)                                # the lower rows show the ground just ahead
    g_excess = grass[low, :, 1].mean() - grass[low, :, [0, 2]].mean()
    c_excess = concrete[low, :, 1].mean() - concrete[low, :, [0, 2]].mean()
    assert g_excess > 20.0 and abs(c_excess) < 10.0


def test_reset_and_random_free_pose():
    sim = make("urban")
    for _ in range(5):
        x, y, yaw = sim.random_free_pose()
        assert W.is_free(sim.world, x, y, terrain=sim.terrain)
        sim.reset_pose(x, y, yaw)
        g = sim.ground_truth()
        assert g.position[:2] == pytest.approx((x, y), abs=0.01)     # settled onto its wheels
        assert not g.flipped
    with pytest.raises(ValueError):
        sim.reset_pose(100.0, 0.0, 0.0)


def test_bad_config_is_a_clear_error():
    with pytest.raises(ConfigError, match="camera_rate_hz"):
        SimConfig(camera_rate_hz=0.0).validate()
    with pytest.raises(ConfigError, match="unknown simulator parameter"):
        SimConfig.from_dict({"camera_fps": 10})
    with pytest.raises(ConfigError, match="lidar_range_min_m"):
        SimConfig(lidar_range_min_m=20.0).validate()
    with pytest.raises(ValueError):
        SimConfig(gps_origin_lat_deg=120.0).validate()


def test_flip_is_detected_and_reset_recovers():
    sim = make("empty")
    q = sim._root_qpos
    sim.data.qpos[q + 2] = 0.16                          # chassis top (0.152 m above base_link) on the ground
    sim.data.qpos[q + 3:q + 7] = (0.0, 1.0, 0.0, 0.0)     # rolled 180 deg about x: upside down
    gt = drive(sim, (0.0, 0.0), 1.0)["ground_truth"]
    assert gt[-1].flipped and sim.flipped
    sim.reset_pose(*sim.random_free_pose())
    gt = drive(sim, (0.0, 0.0), 0.5)["ground_truth"]
    assert not gt[-1].flipped
    # rests on its wheels: base_link (axle height) at the wheel radius above the flat ground
    assert gt[-1].position[2] == pytest.approx(0.098, abs=0.005)
