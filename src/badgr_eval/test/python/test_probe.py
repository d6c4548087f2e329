"""probe.pose_back: the pose a given travel distance before the end of a recorded path."""
import math

import pytest

from badgr_eval.probe import format_rows, pose_back


def test_pose_back_on_a_straight_path():
    # 0.1 m steps along +x from 0 to 3 m: 1.0 m before the end is x = 2.0, heading +x
    path = [[0.1 * i, 0.0] for i in range(31)]
    x, y, yaw, back = pose_back(path, 1.0)
    assert x == pytest.approx(2.0) and y == 0.0 and yaw == pytest.approx(0.0) and back == pytest.approx(1.0)


def test_pose_back_heading_follows_the_path_there():
    # north 2 m, then east 2 m: 3 m before the end is 1 m up the northward leg, heading +y (pi/2)
    path = [[0.0, 0.1 * i] for i in range(21)] + [[0.1 * i, 2.0] for i in range(1, 21)]
    x, y, yaw, back = pose_back(path, 3.0)
    assert (x, y) == pytest.approx((0.0, 1.0)) and yaw == pytest.approx(math.pi / 2)


def test_pose_back_beyond_the_start_clamps_to_it():
    x, y, _, back = pose_back([[0.0, 0.0], [0.1, 0.0], [0.2, 0.0]], 5.0)
    assert (x, y, back) == pytest.approx((0.0, 0.0, 0.2))


def test_pose_back_refuses_a_single_point():
    with pytest.raises(ValueError):
        pose_back([[1.0, 1.0]], 1.0)


def test_format_rows_one_block_per_pose():
    row = {"episode": "e", "outcome": "collision", "reason": "contact with pole_1", "back_m": 1.6,
           "pose": [0, 0, 0], "command": [0.8, -1.0], "contact": True, "collision_max": 0.25,
           "true_end": [1.0, -0.8], "pred_end": [1.1, -0.7], "bumpy_mean": 0.1}
    text = format_rows([row, dict(row, command=[0.8, 1.0], contact=False)])
    assert text.count("before the end") == 1 and "0.8, -1.0      yes" in text and "0.8, +1.0      no" in text
