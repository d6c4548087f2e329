"""The fisheye camera (camera_model: fisheye): where a rendered obstacle lands in the image against the
equidistant projection of its position through MuJoCo's own camera pose, and what the pinhole misses."""
import copy
import math

import mujoco
import numpy as np
import pytest

from badgr_sim import world as W
from badgr_sim.sensors import fisheye_focal
from badgr_sim.simulator import ConfigError, SimConfig, Simulator

TRUNK_R = 0.15


def red_pole_world(bearing_deg, dist_m):
    """The `empty` world with one red cylinder (r 0.15 m, 2 m high) at bearing_deg left of +x, dist_m away."""
    w = W.from_spec('empty', 0)
    w['terrain']['base'] = 'concrete'
    pole = {'name': 'pole', 'kind': 'pole', 'shape': 'cylinder', 'size': [TRUNK_R, 1.0],
            'pos': [dist_m * math.cos(math.radians(bearing_deg)),
                    dist_m * math.sin(math.radians(bearing_deg)), 1.0],
            'rgba': [1.0, 0.0, 0.0, 1.0]}
    w['obstacles'].append(pole)
    W.validate(w)
    return w


def render(world, **cfg):
    sim = Simulator(world, SimConfig(**cfg))
    sim.reset_pose(0.0, 0.0, 0.0)
    mujoco.mj_forward(sim.model, sim.data)
    img = sim.render()
    return sim, img


def red(img):
    img = img.astype(int)
    return (img[..., 0] > 90) & (img[..., 1] < 60) & (img[..., 2] < 60)


def expected_pixel(sim, point):
    """Equidistant projection of a world point through camera "front" (MuJoCo's pose), with the published
    intrinsics."""
    cid = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, 'front')
    pos, rot = sim.data.cam_xpos[cid], sim.data.cam_xmat[cid].reshape(3, 3)
    x, y, z = rot.T @ (np.asarray(point) - pos)          # MuJoCo camera axes: x right, y up, looking along -z
    xo, yo, zo = x, -y, -z                                 # optical: x right, y down, z forward
    theta = math.atan2(math.hypot(xo, yo), zo)
    phi = math.atan2(yo, xo)
    f, _, cx, cy = sim.camera_intrinsics()
    return cx + f * theta * math.cos(phi), cy + f * theta * math.sin(phi), theta


@pytest.mark.parametrize('bearing', [70.0, -70.0, 30.0, 0.0])
def test_a_pole_lands_where_the_equidistant_model_puts_it(bearing):
    world = red_pole_world(bearing, 3.0)
    sim, img = render(world, camera_model='fisheye')
    cid = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, 'front')
    p = world['obstacles'][-1]['pos']
    u, v, theta = expected_pixel(sim, (p[0], p[1], float(sim.data.cam_xpos[cid][2])))
    if abs(bearing) == 70.0:
        assert theta > math.radians(53.0)        # outside the pinhole's view (106 deg across)
    row = int(round(v))
    cols = np.flatnonzero(red(img)[row])
    assert cols.size >= 2, 'no red pixels in row %d (expected the pole at u %.1f)' % (row, u)
    # the pole's axis projects to the middle of its red span (0.15 m at 3 m: about +-3 deg either side)
    assert abs(0.5 * (cols.min() + cols.max() + 1) - u) < 1.5
    half_width_px = fisheye_focal(img.shape[1], 170.0) * math.asin(TRUNK_R / 3.0)
    assert abs(0.5 * (cols.max() + 1 - cols.min()) - half_width_px) < 1.5


def test_the_pinhole_misses_what_the_fisheye_sees_at_70_degrees():
    world = red_pole_world(70.0, 3.0)
    _, pin = render(world)
    _, fish = render(world, camera_model='fisheye')
    assert pin.shape == fish.shape == (120, 160, 3)
    assert red(pin).sum() == 0          # 106 deg across: 53 to either side
    assert red(fish).sum() > 50


def test_straight_ahead_both_cameras_centre_the_pole_and_fisheye_corners_are_black():
    world = red_pole_world(0.0, 4.0)
    _, pin = render(world)
    sim, fish = render(world, camera_model='fisheye')
    for img in (pin, fish):
        cols = np.flatnonzero(red(img)[50])     # above the centre row, which looks at the ground 1.7 m ahead
        assert abs(0.5 * (cols.min() + cols.max() + 1) - 80.0) < 1.0
    # beyond fov / 2 (a corner is 106 deg off axis at 170 deg across): outside the image circle
    assert not fish[0, 0].any() and not fish[-1, -1].any() and not fish[0, -1].any()
    f = fisheye_focal(160, 170.0)
    assert abs(f - 80.0 / math.radians(85.0)) < 1e-9
    # the edge of the circle on the horizontal through the centre is the image's edge: lit pixels there
    assert fish[60, 1].any() and fish[60, 158].any()
    assert sim.camera_distortion() == ('equidistant', [0.0] * 4)
    assert Simulator(world).camera_distortion() == ('plumb_bob', [0.0] * 5)


def test_camera_model_and_fov_are_validated():
    with pytest.raises(ConfigError, match='camera_model'):
        SimConfig(camera_model='fish').validate()
    with pytest.raises(ConfigError, match='camera_fisheye_fov_deg'):
        SimConfig(camera_model='fisheye', camera_fisheye_fov_deg=200.0).validate()
    cfg = SimConfig.from_dict({'camera_model': 'fisheye', 'camera_fisheye_fov_deg': 150})
    assert cfg.camera_model == 'fisheye' and cfg.camera_fisheye_fov_deg == 150.0


def test_a_narrower_fisheye_scales_f_and_the_pole_moves_out():
    world = red_pole_world(30.0, 3.0)
    sim_w, wide = render(world, camera_model='fisheye')
    sim_n, narrow = render(copy.deepcopy(world), camera_model='fisheye', camera_fisheye_fov_deg=120.0)
    f_w, f_n = sim_w.camera_intrinsics()[0], sim_n.camera_intrinsics()[0]
    assert f_n == pytest.approx(f_w * 170.0 / 120.0)
    cw = np.flatnonzero(red(wide).any(0)).mean()
    cn = np.flatnonzero(red(narrow).any(0)).mean()
    assert 80.0 - cn == pytest.approx((80.0 - cw) * f_n / f_w, abs=2.0)   # left of the centre, farther out
