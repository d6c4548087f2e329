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


def test_a_published_record_without_its_world_file_gets_the_generated_world_back(tmp_path):
    # experiments/results/ keeps records/ but no worlds/: a generated world is built again, checked
    import json
    from badgr_eval import records as R
    from badgr_eval.experiment import world_digest
    from badgr_sim import world as W
    world = W.generate("offroad_dense", 9)
    rec = {"world_file": "worlds/offroad_dense_9.yaml", "world_source": {"type": "offroad_dense", "seed": 9},
           "world_digest": world_digest(world)}
    (tmp_path / "records").mkdir()
    path = str(tmp_path / "records" / "e.json")
    with open(path, "w") as f:
        json.dump(rec, f)
    assert R.load_world(rec, path) == world
    # a saved world file wins when there is one
    (tmp_path / "worlds").mkdir()
    W.save(W.generate("wall", 0), str(tmp_path / "worlds" / "offroad_dense_9.yaml"))
    assert R.load_world(rec, path) == W.generate("wall", 0)
    (tmp_path / "worlds" / "offroad_dense_9.yaml").unlink()
    with pytest.raises(ValueError, match="not the world the episode ran in"):
        R.load_world(dict(rec, world_digest="0123456789ab"), path)
    with pytest.raises(OSError, match="not a generated one"):
        R.load_world(dict(rec, world_source={"world": "w/mine.yaml"}), path)
