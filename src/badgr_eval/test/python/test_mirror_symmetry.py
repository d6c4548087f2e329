"""The simulated Jackal is its own mirror image, which is what training's mirror augmentation
(badgr_learning dataset.mirror, `mirror_prob`) assumes: a tree 0.8 m to the left and a left arc give the
camera frame, flipped left <-> right, and the path, with y negated, of a tree 0.8 m to the right and the
right arc. If the camera or the chassis were off the robot's x axis, the mirrored windows would teach the
model a robot that does not exist."""

import numpy as np
import pytest

from badgr_eval import model_checks as mc


@pytest.fixture(scope='module')
def arcs():
    from badgr_sim import glsetup
    glsetup.choose_backend()
    left = mc.drive_arc(mc.tree_world(2.5, 0.8), (-0.4, 0.0, 0.0), (0.8, 0.5), horizon=12, warm_s=0.5)
    right = mc.drive_arc(mc.tree_world(2.5, -0.8), (-0.4, 0.0, 0.0), (0.8, -0.5), horizon=12, warm_s=0.5)
    return left, right


def test_camera_frame_of_the_mirrored_world_is_the_flipped_frame(arcs):
    (fa, _, _, _, _), (fb, _, _, _, _) = arcs
    fa, fb = fa.astype(float), fb.astype(float)
    flipped = np.abs(fb - fa[:, ::-1]).mean()
    plain = np.abs(fb - fa).mean()
    # measured: 2.9 grey levels flipped (the ground's speckle is not symmetric) against 13.1 unflipped
    assert flipped < 5.0 and flipped < 0.4 * plain, (flipped, plain)
    # the tree is where the mirror puts it: the left frame's left half is the right frame's right half
    w = fa.shape[1]
    assert np.abs(fb[:, w // 2:] - fa[:, :w // 2][:, ::-1]).mean() < 5.0


def test_arc_of_the_mirrored_command_is_the_mirrored_path(arcs):
    (_, pa, ca, ta, _), (_, pb, cb, tb, _) = arcs
    assert pa[-1][1] > 1.0                     # the left arc ends well to the left ...
    np.testing.assert_allclose(pb[:, 0], pa[:, 0], atol=0.03)
    np.testing.assert_allclose(pb[:, 1], -pa[:, 1], atol=0.03)   # ... and the right arc as far to the right
    assert ca == cb and ta == tb
