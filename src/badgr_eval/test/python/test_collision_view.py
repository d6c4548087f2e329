"""collisions: the obstacle's bearing from the camera at contact and the path since it was last in view, by
hand arithmetic on a straight run past a pole."""
import pytest

from badgr_eval.collision_view import analyse

# base_link along y = 0 from x = 0 to 2 m in 0.1 m steps (the record's path spacing); camera 0.25 m ahead.
PATH = [[round(0.1 * k, 2), 0.0] for k in range(21)]
POLE = {"name": "pole", "kind": "tree", "shape": "cylinder", "pos": [2.0, 0.7, 1.0], "size": [0.2, 1.0]}
WORLD = {"obstacles": [{"name": "wall", "shape": "box", "pos": [9.0, 9.0, 0.5], "size": [1, 1, 0.5]}, POLE]}


def record(**kw):
    r = {"episode": "e", "outcome": "collision", "path": PATH,
         "collisions": [{"t_s": 3.0, "x": 2.0, "y": 0.0, "geom": "pole"}]}
    r.update(kw)
    return r


def test_a_pole_beside_the_robot_left_both_views_before_contact():
    row = analyse(record(), WORLD, [106.0, 170.0])
    # at x = 2.0 the camera is at (2.25, 0): the pole's axis at atan2(0.7, -0.25) = 109.65 deg (left), 0.743 m
    # away, half-width asin(0.2 / 0.743) = 15.61 deg, so its nearest edge at 94.0 deg: outside 53 and 85
    assert row["bearing_deg"] == pytest.approx(109.7, abs=0.05)
    assert row["edge_bearing_deg"] == pytest.approx(94.0, abs=0.05)
    assert not row["in_view_106"] and not row["in_view_170"]
    # 106 deg: edge 48.6 deg at x = 1.4 (in), 54.7 at x = 1.5 (out): 0.6 m of path since
    assert row["m_since_in_view_106"] == pytest.approx(0.6)
    # 170 deg: edge 77.5 deg at x = 1.8 (in), 85.9 at x = 1.9 (out): 0.2 m since
    assert row["m_since_in_view_170"] == pytest.approx(0.2)


def test_ahead_it_is_in_view_and_mirrored_the_bearing_turns_negative():
    ahead = dict(POLE, pos=[2.8, 0.1, 1.0])
    row = analyse(record(), {"obstacles": [ahead]}, [106.0])
    assert row["in_view_106"] and row["m_since_in_view_106"] == 0.0 and row["edge_bearing_deg"] == 0.0
    right = dict(POLE, pos=[2.0, -0.7, 1.0])
    row = analyse(record(), {"obstacles": [right]}, [106.0])
    assert row["bearing_deg"] == pytest.approx(-109.7, abs=0.05)


def test_other_outcomes_and_unknown_obstacles_give_no_row():
    assert analyse(record(outcome="goal"), WORLD, [106.0]) == {}
    assert analyse(record(collisions=[{"geom": "nothing"}]), WORLD, [106.0]) == {}
