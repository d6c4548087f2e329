"""plan_bag: the one topic per suffix, camera frames as RGB, a profile's camera block."""
import types

import numpy as np
import pytest

from badgr_eval import plan_bag


class _Bag:
    filename = "run.bag"

    def __init__(self, topics):
        self._topics = topics

    def get_type_and_topic_info(self):
        return types.SimpleNamespace(topics=dict.fromkeys(self._topics))


def test_topic_in_any_namespace_and_only_one():
    assert plan_bag.topic(_Bag(["/robot/camera/image_raw", "/planner/plan"]), "camera/image_raw", "t") == \
        "/robot/camera/image_raw"
    with pytest.raises(SystemExit, match="t: run.bag: no topic planner/plan"):
        plan_bag.topic(_Bag(["/camera/image_raw"]), "planner/plan", "t")
    with pytest.raises(SystemExit, match="more than one"):
        plan_bag.topic(_Bag(["/a/planner/plan", "/b/planner/plan"]), "planner/plan", "t")


def _image(encoding, pixels, step_pad=0):
    h, w, _ = pixels.shape
    rows = np.concatenate([pixels.reshape(h, 3 * w), np.zeros((h, step_pad), np.uint8)], 1)
    return types.SimpleNamespace(encoding=encoding, height=h, width=w, step=3 * w + step_pad,
                                 data=rows.tobytes())


def test_rgb_swaps_bgr_and_skips_row_padding():
    px = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)      # 2 rows of 3 pixels
    assert (plan_bag.rgb(_image("rgb8", px, step_pad=2)) == px).all()
    assert (plan_bag.rgb(_image("bgr8", px)) == px[:, :, ::-1]).all()
    with pytest.raises(ValueError, match="mono8"):
        plan_bag.rgb(types.SimpleNamespace(encoding="mono8"))


def test_profile_camera(tmp_path):
    p = tmp_path / "robot.yaml"
    p.write_text("camera: {x_m: 0.25, y_m: 0.0, z_m: 0.14, pitch_rad: 0.14}\n")
    assert plan_bag.profile_camera(str(p)) == {"x_m": 0.25, "y_m": 0.0, "z_m": 0.14, "pitch_rad": 0.14}
    p.write_text("name: no camera\n")
    assert plan_bag.profile_camera(str(p)) is None
