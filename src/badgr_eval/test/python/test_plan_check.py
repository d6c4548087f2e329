"""plan_check: the executed plan against constant yaw rates, by hand arithmetic on a stub model, and a bag
round trip with the shipped model."""
import json
import os

import numpy as np
import pytest

torch = pytest.importorskip('torch')
rosbag = pytest.importorskip('rosbag')
rospkg = pytest.importorskip('rospkg')

from badgr_eval import plan_check as PC  # noqa: E402
from badgr_planner.reference import ReferencePlanner, unicycle_model  # noqa: E402

_unicycle = unicycle_model()   # no events; positions from unicycle kinematics (dt 0.25 s)


def test_a_goal_to_the_left_is_missed_by_a_right_turn_and_found_by_the_constants():
    H = 4
    ref = ReferencePlanner(_unicycle, num_samples=1, horizon=H)
    # the planner's limits: -1 .. 1 rad/s in 5 -> -1, -0.5, 0, 0.5, 1 rad/s, at its fixed 0.8 m/s
    limits = {'fixed_linear_mps': 0.8, 'angular_min_radps': -1.0, 'angular_max_radps': 1.0}
    consts = PC.constant_sequences(H, 5, limits)
    assert consts[:, 0, 1].tolist() == [-1.0, -0.5, 0.0, 0.5, 1.0] and (consts[:, :, 0] == 0.8).all()
    img = torch.zeros(1, 96, 128, 3, dtype=torch.uint8)
    executed = np.array([[0.8, -1.0]] * H)
    r_exe, r_const, coll = PC.check_plan(_unicycle, img, executed, (0.0, 10.0), consts, ref)
    # straight: every predicted position on +x, 90 degrees off the goal: angle / pi = 0.5 at every step, no
    # collision and no bumpiness, mean over the horizon: R = -0.5
    assert r_const[2] == pytest.approx(-0.5, abs=1e-6)
    # the executed hard right is the constant -1 (same sequence, same reward), and the worst
    assert r_exe == pytest.approx(r_const[0], abs=1e-6)
    assert int(np.argmax(r_const)) == 4 and r_const[4] > r_const[3] > r_const[2] > r_exe
    assert coll.shape == (H,) and float(coll.max()) == 0.0


def _image_msg(stamp, encoding='rgb8', h=120, w=160):
    from sensor_msgs.msg import Image
    m = Image()
    m.header.stamp = stamp
    m.height, m.width, m.encoding = h, w, encoding
    ch = 1 if encoding == 'mono8' else 3
    m.step = w * ch
    rng = np.random.default_rng(int(stamp.to_sec() * 10))
    m.data = rng.integers(0, 256, h * w * ch, dtype=np.uint8).tobytes()
    return m


def _plan_msg(stamp, H, w):
    from badgr_msgs.msg import Plan
    p = Plan()
    p.header.stamp = stamp
    p.policy = 'badgr'
    p.linear_mps = [0.8] * H
    p.angular_radps = [w] * H
    p.goal_distance_m, p.goal_bearing_rad = 10.0, 0.5
    return p


def _write_bag(path, H, encoding='rgb8', plan_steps=None):
    import rospy
    with rosbag.Bag(path, 'w') as bag:
        for k in range(6):   # a plan every 0.5 s, each on its own frame
            t = rospy.Time.from_sec(1.0 + 0.5 * k)
            bag.write('camera/image_raw', _image_msg(t, encoding), t)
            bag.write('planner/plan', _plan_msg(t, plan_steps or H, -1.0 + 0.4 * k), t)


def test_bag_round_trip_with_the_shipped_model(tmp_path, capsys):
    model = os.path.join(rospkg.RosPack().get_path('badgr_planner'), 'models', 'default', 'model.pt')
    with open(os.path.join(os.path.dirname(model), 'model.json')) as f:
        H = json.load(f)['horizon']
    bag = str(tmp_path / 'run.bag')
    _write_bag(bag, H)
    rows, summary = PC.run(bag, model, every_s=0.9, n_constants=5)
    # plans at 1.0 ... 3.5 s every 0.5 s, one per 0.9 s: 1.0, 2.0, 3.0
    assert [r['t'] for r in rows] == pytest.approx([1.0, 2.0, 3.0])
    assert [r['executed_w0'] for r in rows] == pytest.approx([-1.0, -0.2, 0.6])
    for r in rows:
        assert r['best_constant_w'] in (-1.0, -0.5, 0.0, 0.5, 1.0)
        assert r['gap'] == pytest.approx(r['best_constant_reward'] - r['executed_reward'])
    # the first plan is the constant -1 rad/s itself: no constant can score below it
    assert rows[0]['gap'] >= -1e-6
    assert summary['plans'] == 3 and summary['beaten_by_margin'] == sum(r['gap'] > 0.05 for r in rows)
    # the CLI prints the same summary as its last line
    assert PC.main([bag, '--model', model, '--every-s', '0.9', '--constants', '5']) == 0
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1]) == summary
    # only the last second: the plans at 2.5 ... 3.5 s, one per 0.9 s: 2.5, 3.5
    rows, _ = PC.run(bag, model, every_s=0.9, last_s=1.0, n_constants=5)
    assert [r['t'] for r in rows] == pytest.approx([2.5, 3.5])


def test_bad_bags_are_refused_with_a_reason(tmp_path):
    model = os.path.join(rospkg.RosPack().get_path('badgr_planner'), 'models', 'default', 'model.pt')
    with open(os.path.join(os.path.dirname(model), 'model.json')) as f:
        H = json.load(f)['horizon']
    mono = str(tmp_path / 'mono.bag')
    _write_bag(mono, H, encoding='mono8')
    with pytest.raises(SystemExit, match='encoding'):
        PC.run(mono, model)
    other = str(tmp_path / 'other.bag')
    _write_bag(other, H, plan_steps=H - 4)
    with pytest.raises(SystemExit, match="model's %d steps" % H):
        PC.run(other, model)
    empty = str(tmp_path / 'empty.bag')
    with rosbag.Bag(empty, 'w'):
        pass
    with pytest.raises(SystemExit, match='no topic'):
        PC.run(empty, model)
