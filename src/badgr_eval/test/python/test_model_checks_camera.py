"""model_checks (arc_check, and through it `probe`) render the frame with the camera the model was trained on
(its model.json): a fisheye model fed a pinhole frame gave the thick-grass diagnosis of the self-improvement
models its first "from rest" numbers, until this was fixed. A recording stand-in for the model keeps the
frame it was given; the simulator's fisheye is black beyond its 170 degrees (the image's corners), the
pinhole is not."""
import math

import numpy as np
import pytest

torch = pytest.importorskip('torch')

from badgr_eval import model_checks as mc  # noqa: E402


class Recording:
    """A model's call signature (images uint8 [B, h, w, 3], actions [K, H, 2]) that keeps the image."""

    def __init__(self):
        self.images = []

    def __call__(self, img, acts):
        self.images.append(img.numpy()[0])
        k, h = acts.shape[:2]
        return torch.zeros(k, h), torch.zeros(k, h), torch.zeros(k, h, 2)


def meta(camera=None):
    m = {'horizon': 2, 'image_height': 120, 'image_width': 160}
    if camera is not None:
        m['camera'] = camera
    return m


def test_sim_config_takes_the_models_camera():
    assert mc.sim_config(meta()).camera_model == 'pinhole'
    fish = mc.sim_config(meta({'model': 'fisheye', 'fov_deg': 150.0}))
    assert (fish.camera_model, fish.camera_fisheye_fov_deg) == ('fisheye', 150.0)
    # a pinhole with a known horizontal field of view: 106.26 deg across 4:3 is SimConfig's 90 deg vertical
    pin = mc.sim_config(meta({'model': 'pinhole', 'fov_deg': 2 * math.degrees(math.atan(4.0 / 3.0))}))
    assert pin.camera_fovy_deg == pytest.approx(90.0, abs=0.01)


@pytest.fixture(scope='module')
def empty_world():
    from badgr_sim import glsetup
    glsetup.choose_backend()
    from badgr_sim import world as W
    return W.from_spec('empty', 0)


@pytest.mark.parametrize('camera, black_corners',
                         [(None, False), ({'model': 'fisheye', 'fov_deg': 170.0}, True)])
def test_arc_check_renders_the_models_camera(empty_world, camera, black_corners):
    net = Recording()
    rows = mc.arc_check(net, empty_world, (0.0, 0.0, 0.0), [(0.8, 0.0)], meta(camera), warm_s=0.25)
    assert len(rows) == 1 and len(net.images) == 1
    frame = net.images[0]
    corners = np.stack([frame[:4, :4], frame[:4, -4:], frame[-4:, :4], frame[-4:, -4:]])
    assert (corners.max() == 0) == black_corners, corners.max()
    assert frame[50:70, 70:90].max() > 0   # the centre sees the world either way
