"""The shipped default model against the simulator on rendered frames (issue: "the model must predict
turns"): for constant commands (0.8 m/s, w) held for the model's horizon (model.json: H 12, 3 s) from the
same moving state, the predicted end point's lateral offset is within 15 % (the issue's target) of what the
robot's odometry measured (the source of the position labels; the ground truth differs by the sideslip
odometry cannot see, about 10-20 % at 1 rad/s, and is checked more loosely), turns in open space are not
predicted as collisions, bumpiness follows the terrain, not the turn, and a tree reads the same on the
left as on the right.

A candidate model is checked the same way before it is shipped: BADGR_CHECK_MODEL=RUN/model.pt pytest
test_model_checks.py (the default: models/default/model.pt of badgr_planner)."""

import math
import os

import pytest

# slow: renders simulator frames and drives arcs in it (about a minute); left out of `make test-fast`.
pytestmark = pytest.mark.slow

torch = pytest.importorskip('torch')
rospkg = pytest.importorskip('rospkg')

from badgr_eval import model_checks as mc  # noqa: E402

COMMANDS = [(0.8, -1.0), (0.8, -0.5), (0.8, 0.0), (0.8, 0.5), (0.8, 1.0)]


@pytest.fixture(scope='module')
def model():
    from badgr_learning.model import load_for_inference
    path = os.environ.get('BADGR_CHECK_MODEL') or os.path.join(
        rospkg.RosPack().get_path('badgr_planner'), 'models', 'default', 'model.pt')
    torch.set_num_threads(1)
    return load_for_inference(path), mc.model_meta(path)   # its horizon and image size from model.json


@pytest.fixture(scope='module')
def worlds():
    from badgr_sim import glsetup
    glsetup.choose_backend()
    from badgr_sim import world as W
    return {'empty': W.from_spec('empty', 0), 'grass_concrete': W.from_spec('grass_concrete', 0)}


@pytest.fixture(scope='module')
def concrete_rows(model, worlds):
    # empty: 20 x 20 m of concrete, the robot at the origin facing east: 10 m from any wall
    net, meta = model
    return mc.arc_check(net, worlds['empty'], (0.0, 0.0, 0.0), COMMANDS, meta)


def test_true_arcs_are_open_and_on_concrete(concrete_rows):
    for r in concrete_rows:
        assert not r['contact'] and set(r['terrains']) == {0}, r


def test_hard_turns_lateral_offset_within_15_percent(concrete_rows):
    for r in concrete_rows:
        if abs(r['command'][1]) < 1.0:
            continue
        true_y, odom_y, pred_y = r['true_end'][1], r['odom_end'][1], r['pred_end'][1]
        # a 1 rad/s arc at 0.8 m/s over 3 s: the unicycle gives 0.8 (1 - cos 3) = 1.59 m sideways (1.13 m
        # over 2 s), the 6 rad/s^2 ramp takes some off (odometry ~1.6 m), the body's sideslip more (ground
        # truth ~1.5 m)
        assert abs(true_y) > 0.6 and abs(odom_y) > abs(true_y), r
        # the target, 15 %; the shipped model is within 8.3 % (-1 rad/s) and 7.3 % (+1 rad/s) of
        # odometry at 3 s (models/default/README.md)
        assert abs(pred_y - odom_y) <= 0.15 * abs(odom_y), r
        assert abs(pred_y - true_y) <= 0.5 * abs(true_y), r


def test_turn_direction_is_ordered(concrete_rows):
    ys = [r['pred_end'][1] for r in concrete_rows]   # w = -1 .. 1: right to left
    assert ys == sorted(ys), ys


def test_no_collision_predicted_for_turns_in_open_space(concrete_rows):
    for r in concrete_rows:   # the nearest wall is 10 m away: nothing within the 2.4 m of any arc
        assert r['collision_max'] < 0.2, r


def test_bumpiness_follows_terrain_not_turning(model, worlds, concrete_rows):
    # grass_concrete: grass for x >= 0; starting at x = 4 m heading east keeps every arc on grass
    net, meta = model
    grass_rows = mc.arc_check(net, worlds['grass_concrete'], (4.0, 0.0, 0.0), COMMANDS, meta)
    for r in grass_rows:
        assert set(r['terrains']) == {1}, r
    worst_concrete = max(r['bumpy_mean'] for r in concrete_rows)
    best_grass = min(r['bumpy_mean'] for r in grass_rows)
    # the bumpy head is trained with pos_weight 0.2 (the released code), so its output is not a calibrated
    # probability: the test asks for separation at every yaw rate, not for a level
    assert best_grass > 3.0 * worst_concrete, (concrete_rows, grass_rows)


def test_true_bumpy_labels_follow_the_terrain_not_the_turn(worlds):
    # the truth beside the model's bumpiness (drive_arc bumpiness=True: the project's labeller on the
    # simulator's IMU, the export's 0.12 rad/s per 0.25-s step): on grass every arc's steps are bumpy
    # whatever the turn, on concrete none; measured 0.83-1.0 and 0.0 (x = 4 m east on grass, x = -6 m west
    # on concrete)
    for w in (-1.0, 0.0, 1.0):
        grass = mc.drive_arc(worlds['grass_concrete'], (4.0, 0.0, 0.0), (0.8, w), 12, warm_s=0.5,
                             bumpiness=True)
        concrete = mc.drive_arc(worlds['grass_concrete'], (-6.0, 0.0, math.pi), (0.8, w), 12, warm_s=0.5,
                                bumpiness=True)
        assert set(grass[3]) == {1} and set(concrete[3]) == {0}
        g = [b for _, b in grass[5]]
        c = [b for _, b in concrete[5]]
        assert None not in g and None not in c
        assert sum(g) >= 9 and sum(c) == 0, (w, grass[5], concrete[5])


def test_a_tree_on_the_left_reads_as_one_on_the_right(model, worlds):
    # a tree 2.4 m ahead of the robot (it starts 0.4 m behind the origin) and 0.9 m to one side, on dirt (a
    # cylinder, its own mirror image, unlike a rock): the half turn toward it hits it, the half turn away is
    # free. The model of 4.0 h of data before the mirror
    # augmentation read the turn into it as 0.61 on the left and 0.99 on the right; the shipped model reads
    # 0.90 and 0.83 (models/default/README.md, "Left and right").
    net, meta = model
    into = {}
    for side in (+1, -1):
        commands = [(0.8, side * 0.5), (0.8, -side * 0.5)]
        world = mc.tree_world(2.0, side * 0.9, base='dirt')
        rows = mc.arc_check(net, world, (-0.4, 0.0, 0.0), commands, meta, warm_s=0.5)
        towards, away = rows
        assert towards['contact'] and not away['contact'], rows
        assert towards['collision_max'] > 0.5 and away['collision_max'] < 0.1, rows
        into[side] = towards['collision_max']
    assert abs(into[+1] - into[-1]) < 0.2, into


def test_bumpiness_depends_on_the_turn_at_a_terrain_edge(model, worlds):
    # 0.8 m from the edge of grass_concrete, driving along it: only the hard turn toward the other terrain
    # (w -1 from concrete, +1 from grass) reaches it over the horizon's last 4 steps (ground truth). The bumpy
    # head must read that turn bumpier (from concrete) or smoother (from grass) than every arc that stays.
    # The shipped model: 0.069 against at most 0.019 from concrete, 0.575 against at least 0.699 from grass
    # (models/default/README.md); issue #28 asks for far more (>= 0.4 and <= 0.3: doc/experiments.md).
    net, meta = model
    r = mc.edge_check(net, worlds['grass_concrete'], meta)
    for side, sign in (('concrete', +1), ('grass', -1)):
        rows = r[side]
        cross = [x for x in rows if x['crosses']]
        stay = [x for x in rows if not any(t != rows[2]['late_terrains'][0] for t in x['late_terrains'])]
        assert [x['command'][1] for x in cross] == [-1.0 if side == 'concrete' else 1.0], rows
        assert len(stay) >= 3, rows
        for s in stay:
            assert sign * (cross[0]['late_bumpy'] - s['late_bumpy']) > 0, (side, rows)


def test_a_trunk_squarely_in_the_way_reads_high_on_either_side_of_a_turn(model, worlds):
    # model_checks.pass_check (rosrun badgr_eval clearance): a tree trunk (r 0.25 m) 0.3 m off the arc's
    # middle step touches the robot on either side of a straight run and of a 0.5 rad/s turn, and one 0.8 m
    # off touches on none (the simulator: contact up to 0.44-0.48 m off, the outside of the turn up to
    # 0.48-0.52). The model reads the 0.3-m trunks above 0.5 (the shipped model 0.59-0.94) and the 0.8-m ones
    # below 0.1 (0.01-0.03). In between it leans to the inside of the turn, which the test leaves to the
    # clearance tool (doc/experiments.md, "What BADGR hits off-road").
    net, meta = model
    rows = mc.pass_check(net, meta, yaw_rates=(0.0, -0.5, 0.5), offsets_m=(0.3, 0.8))
    at = {(r['yaw_rate'], r['side'], r['offset_m']): r for r in rows}
    assert len(at) == 12
    for (w, side, off), r in at.items():
        assert r['contact'] == (off == 0.3), r
        assert (r['collision_max'] > 0.5) if off == 0.3 else (r['collision_max'] < 0.1), r
