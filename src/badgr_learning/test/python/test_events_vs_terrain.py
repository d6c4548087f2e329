"""events_vs_terrain on a hand-made sim bag: terrain seconds, thick-grass entries, event onsets classified
by the ground truth of the second before."""
import json
import os

import pytest

from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))


def test_counts_by_hand(tmp_path, msgs, capsys):
    rosbag = pytest.importorskip('rosbag')
    import rospy
    evt = load_executable(os.path.join(HERE, '..', '..', 'scripts', 'events_vs_terrain'), 'events_vs_terrain')
    path = str(tmp_path / 'a.bag')
    # 10 Hz ground truth for 10 s: dirt 0-3 s, thick grass 3-5 s, dirt 5-8 s, thick grass 8-10 s
    # (2 entries); a contact at 6.5 s
    with rosbag.Bag(path, 'w') as b:
        for i in range(101):
            t = i * 0.1
            g = msgs.SimGroundTruth()
            g.terrain = 3 if (3.0 <= t < 5.0 or t >= 8.0) else 4
            g.in_contact = abs(t - 6.5) < 0.05
            b.write('sim/ground_truth/state', g, rospy.Time.from_sec(t + 1.0))
        # events: stuck from 4.5 s (on for 3 messages: one onset), impact at 6.6 s, impact at 7.8 s
        for t, on, kind in ((4.5, 1, 3), (4.6, 1, 3), (4.7, 1, 3), (4.8, 0, 0), (6.6, 1, 2), (6.7, 0, 0),
                            (7.8, 1, 2), (7.9, 0, 0)):
            c = msgs.Collision()
            c.collision, c.kind = bool(on), kind
            b.write('events/collision', c, rospy.Time.from_sec(t + 1.0))
    assert evt.main([path]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res['bags'] == 1 and res['seconds'] == pytest.approx(10.0)
    # a 0.1 s step counts for the terrain at its end: thick grass for the steps ending at 3.0-4.9 s (20) and
    # 8.0-10.0 s (21): 4.1 s; dirt the other 59
    assert res['terrain_seconds'] == {'dirt': pytest.approx(5.9), 'thick_grass': pytest.approx(4.1)}
    assert res['thick_grass_entries'] == 2
    # the stuck in thick grass, the impact 0.1 s after the contact, and one at 7.8 s with neither in 1 s
    assert res['events'] == {'stuck/thick_grass': 1, 'impact/contact': 1, 'impact/neither': 1}


def test_a_bag_without_ground_truth_is_an_error(tmp_path, msgs, capsys):
    rosbag = pytest.importorskip('rosbag')
    import rospy
    evt = load_executable(os.path.join(HERE, '..', '..', 'scripts', 'events_vs_terrain'), 'events_vs_terrain')
    path = str(tmp_path / 'robot.bag')
    with rosbag.Bag(path, 'w') as b:
        b.write('events/collision', msgs.Collision(), rospy.Time.from_sec(1.0))
    assert evt.main([path]) == 2
    assert 'no sim/ground_truth/state' in capsys.readouterr().err
