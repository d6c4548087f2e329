"""The recorded planner inputs are stored at the model's image size, read from its model.json."""
import json

import numpy as np
import pytest

from badgr_planner import inputs


def _model(tmp_path, h, w):
    (tmp_path / 'model.json').write_text(json.dumps({'image_height': h, 'image_width': w}))
    return str(tmp_path / 'best.pt')  # model.json is the file beside the .pt, whatever its name


def test_model_image_hw_reads_model_json(tmp_path):
    assert inputs.model_image_hw(_model(tmp_path, 72, 100)) == (72, 100)


def test_from_bag_resizes_to_the_model_size(tmp_path):
    rosbag = pytest.importorskip('rosbag')
    import rospy
    from badgr_msgs.msg import Plan
    from sensor_msgs.msg import Image
    path = str(tmp_path / 'episode.bag')
    with rosbag.Bag(path, 'w') as bag:
        for k in range(3):  # plans at 0, 0.25, 0.5 s, each with the 8 x 12 camera frame it planned on
            stamp = rospy.Time(10, 250000000 * k)
            img = Image(height=8, width=12, encoding='rgb8', step=36,
                        data=np.full((8, 12, 3), 40 * k, np.uint8).tobytes())
            img.header.stamp = stamp
            plan = Plan(linear_mps=[0.8, 0.8], angular_radps=[0.1 * k, 0.0], goal_bearing_rad=0.0,
                        goal_distance_m=5.0)
            plan.header.stamp = stamp
            bag.write('camera/image_raw', img, stamp)
            bag.write('planner/plan', plan, stamp)
    rec = inputs.from_bag(path, inputs.model_image_hw(_model(tmp_path, 4, 6)))
    # steps 1 and 2 (step 0 has no previous plan), frames halved to the model's 4 x 6 (area: constant
    # frames stay constant, 40 and 80)
    assert rec['images'].shape == (2, 4, 6, 3)
    assert rec['images'][1].min() == rec['images'][1].max() == 80
    assert np.allclose(rec['means'][0], [[0.8, 0.0], [0.8, 0.0]])  # step 0's plan: (0.8, 0.1 * 0), (0.8, 0)
    assert np.allclose(rec['goals'], [[5.0, 0.0], [5.0, 0.0]])  # 5 m at bearing 0
    assert np.allclose(rec['elapsed'], 0.25)
