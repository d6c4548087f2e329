"""probe.pose_back: the pose a given travel distance before the end of a recorded path."""
import math

import pytest

from badgr_eval.probe import (collision_summary, format_collision_summary, format_rows, format_turn_summary,
                              pose_back, turn_summary)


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
    assert "true bumpy" in text and text.rstrip().endswith("-")      # no true label in this row


def _arc(episode, back_m, w, bumpy, true, terrains, contact=False):
    return {"episode": episode, "back_m": back_m, "command": [0.8, w], "bumpy_mean": bumpy,
            "bumpy_true": true, "terrains": terrains, "contact": contact}


def test_turn_summary_keeps_frames_on_one_terrain_and_differences_against_the_straight_arc():
    grass, concrete = [1] * 12, [0] * 12
    rows = [_arc("a", 2.0, w, b, 1.0, grass) for w, b in ((-1.0, 0.80), (0.0, 0.85), (1.0, 0.65))]
    rows += [_arc("a", 4.0, w, b, 0.5, grass) for w, b in ((-1.0, 0.90), (0.0, 0.85), (1.0, 0.75))]
    # left out: one arc crosses onto concrete; one arc touches an obstacle
    rows += [_arc("b", 2.0, w, 0.5, 1.0, grass if w else grass[:6] + concrete[:6]) for w in (-1.0, 0.0, 1.0)]
    rows += [_arc("c", 2.0, w, 0.5, 1.0, grass, contact=(w == 1.0)) for w in (-1.0, 0.0, 1.0)]
    rows += [_arc("d", 2.0, w, b, 0.0, concrete) for w, b in ((-1.0, 0.05), (0.0, 0.04), (1.0, 0.04))]
    s = {(e["terrain"], e["command"][1]): e for e in turn_summary(rows)}
    assert set(s) == {("grass", w) for w in (-1.0, 0.0, 1.0)} | {("concrete", w) for w in (-1.0, 0.0, 1.0)}
    left = s[("grass", 1.0)]
    # frames a@2 and a@4: 0.65 - 0.85 and 0.75 - 0.85, both lower; model mean 0.70, true (1.0 + 0.5) / 2
    assert left["frames"] == 2 and left["model_bumpy"] == pytest.approx(0.70)
    assert left["minus_straight"] == pytest.approx(-0.15) and left["lower_than_straight"] == 2
    assert left["true_bumpy"] == pytest.approx(0.75)
    right = s[("grass", -1.0)]
    assert right["minus_straight"] == pytest.approx(0.0) and right["lower_than_straight"] == 1
    assert s[("grass", 0.0)]["minus_straight"] == 0.0 and s[("grass", 0.0)]["lower_than_straight"] == 0
    assert s[("concrete", -1.0)]["minus_straight"] == pytest.approx(0.01)
    text = format_turn_summary(turn_summary(rows))
    assert "grass        0.8, +1.0      2       0.700        0.750       -0.150 (2 of 2)" in text
    assert "no frame" in format_turn_summary(turn_summary(rows[6:12]))


def _coll(episode, back_m, p, contact):
    return {"episode": episode, "back_m": back_m, "collision_max": p, "contact": contact}


def test_collision_summary_pools_the_arcs_and_ranks_within_each_frame():
    # frame a: contact arcs 0.9 and 0.4, free 0.6 -> pairs (0.9 > 0.6) right, (0.4 < 0.6) wrong
    # frame b: contact 0.3, free 0.3 and 0.1 -> a tie (half) and one right; pairs: 1 + 0 + 0.5 + 1 of 4
    rows = [_coll("a", 1.6, 0.9, True), _coll("a", 1.6, 0.4, True), _coll("a", 1.6, 0.6, False),
            _coll("b", 1.6, 0.3, True), _coll("b", 1.6, 0.3, False), _coll("b", 1.6, 0.1, False)]
    s = collision_summary(rows)
    assert (s["arcs"], s["contact_arcs"], s["frame_pairs"]) == (6, 3, 4)
    assert s["p_contact"] == pytest.approx(1.6 / 3) and s["p_free"] == pytest.approx(1.0 / 3)
    assert s["frame_pairs_right"] == pytest.approx(2.5 / 4)
    # pooled: contact {0.9, 0.4, 0.3} against free {0.6, 0.3, 0.1}: 9 pairs, 1 + 0 + ... by hand:
    # 0.9 beats all 3; 0.4 beats 0.3 and 0.1; 0.3 ties 0.3 and beats 0.1 -> (3 + 2 + 1.5) / 9
    assert s["auc"] == pytest.approx(6.5 / 9)
    text = format_collision_summary(s)
    assert "3 of 6 arcs with contact" in text and "AUC 0.72" in text and "0.62 of 4" in text


def test_collision_summary_without_contacts_has_no_auc():
    s = collision_summary([_coll("a", 1.6, 0.2, False), _coll("a", 1.6, 0.1, False)])
    assert s["contact_arcs"] == 0 and s["auc"] is None and s["p_contact"] is None and s["frame_pairs"] == 0
    assert "AUC -" in format_collision_summary(s)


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
