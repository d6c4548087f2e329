"""The planned path projected into the onboard camera (path_overlay) against hand arithmetic of the pinhole
model, with the simulated Jackal's camera: 160 x 120 px, vertical field of view 90 deg, so
fx = fy = 0.5 * 120 / tan(45 deg) = 60 px, cx = 80, cy = 60 (badgr_sim Simulator.camera_intrinsics);
mounted 0.25 m ahead of and 0.14 m above base_link, pitched down 8 deg; the ground 0.098 m below
base_link, so the lens is h = 0.238 m above the ground."""
import math

import numpy as np
import pytest

from badgr_eval import path_overlay as P

K = np.array([[60.0, 0, 80.0], [0, 60.0, 60.0], [0, 0, 1]])
D = np.zeros(5)
TH = math.radians(8.0)
H = 0.238


class Info:
    K = K.ravel().tolist()
    D = [0.0] * 5


def test_point_straight_ahead_lands_on_the_centre_column_below_the_horizon():
    # d = 2 m ahead of the lens on the ground: 0.1184 rad below the horizontal, the optical axis 0.1396 rad
    # below it, so v = cy + fy tan(atan(h / d) - 8 deg) = 60 + 60 tan(-0.021183) = 58.729 px; u = cx = 80
    uv, front = P.project([[0.25 + 2.0, 0.0, -0.098]], K, D, P.SIM_CAMERA)
    assert front[0]
    assert uv[0, 0] == pytest.approx(80.0, abs=1e-9)
    assert uv[0, 1] == pytest.approx(60 + 60 * math.tan(math.atan(H / 2.0) - TH), abs=1e-6)
    assert uv[0, 1] == pytest.approx(58.7288, abs=1e-3)
    # the horizon (a point far ahead at the lens' height) is at v = cy - fy tan(8 deg) = 51.567 px
    far, _ = P.project([[1e6, 0.0, 0.14]], K, D, P.SIM_CAMERA)
    assert far[0, 1] == pytest.approx(60 - 60 * math.tan(TH), abs=1e-3)
    assert far[0, 1] < uv[0, 1]                     # the ground point is below the horizon
    # 1 m ahead: v = 60 + 60 tan(0.23365 - 0.13963) = 65.658 px (nearer points lower in the image)
    uv1, _ = P.project([[1.25, 0.0, -0.098]], K, D, P.SIM_CAMERA)
    assert uv1[0, 1] == pytest.approx(65.6583, abs=1e-3)


def test_point_to_the_left_lands_left_of_centre():
    # (d, y) = (2, 1) m: depth along the optical axis Z = d cos 8 + h sin 8 = 2.01366 m, X_opt = -y = -1 m,
    # so u = 80 - 60 / 2.01366 = 50.204 px; v as for the point straight ahead (58.729 px)
    uv, _ = P.project([[2.25, 1.0, -0.098]], K, D, P.SIM_CAMERA)
    z = 2.0 * math.cos(TH) + H * math.sin(TH)
    assert uv[0, 0] == pytest.approx(80 - 60 / z, abs=1e-6) and uv[0, 0] == pytest.approx(50.204, abs=1e-3)
    assert uv[0, 1] == pytest.approx(58.7288, abs=1e-3)


def test_points_behind_the_lens_are_not_projected():
    uv, front = P.project([[0.0, 0.0, -0.098], [0.25, 0.0, 0.0], [3.0, 0.0, -0.098]], K, D, P.SIM_CAMERA)
    assert front.tolist() == [False, False, True] and np.isnan(uv[:2]).all()


def test_draw_plan_draws_a_straight_plan_down_the_centre_column_coloured_by_collision():
    img = np.zeros((120, 160, 3), np.uint8)
    x = [0.25 * (k + 1) * 4 for k in range(8)]          # 1 m per step straight ahead: 1 .. 8 m
    out = P.draw_plan(img, x, [0.0] * 8, K, D, collision_prob=[1.0] * 8)
    assert (img == 0).all()                              # drawn on a copy
    drawn = np.argwhere(out.any(axis=2))
    assert len(drawn) > 50
    # every drawn pixel is near the centre column and below the horizon (v >= 51.57 - dot radius)
    assert np.abs(drawn[:, 1] - 80).max() <= 6 and drawn[:, 0].min() >= 51 - 4
    # red where the collision probability is 1
    r, g, _ = out[drawn[:, 0], drawn[:, 1]].astype(int).T
    assert (r >= g).all() and r.max() == 255
    # the nearest dot (1 m ahead of base_link, 0.75 m ahead of the lens: v = 60 + 60 tan(atan(0.238 / 0.75)
    # - 8 deg) = 70.8 px) is drawn there
    v1 = 60 + 60 * math.tan(math.atan(H / 0.75) - TH)
    assert out[int(round(v1)), 80].any()


def test_draw_plan_msg_reads_camera_info_and_plan():
    class Plan:
        position_x_m = [1.0, 2.0]
        position_y_m = [0.0, 0.5]
        collision_prob = [0.0, 0.0]
        bumpy_prob = [0.0, 0.9]
    out = P.draw_plan_msg(np.zeros((120, 160, 3), np.uint8), Plan, Info)
    px = out.reshape(-1, 3)
    assert (px[:, 1] == 255).any() and (px[:, 2] > 0).any()   # green path, blue bumpy ring


def test_projection_matches_the_simulators_camera():
    """Ground truth: the `wall` test world's wall (near face x = 3.0 m, 1 m high) rendered by the simulator's
    camera at 640 x 480 from the start pose; the wall's bottom edge on the centre column is where the ground
    point (3.0, 0) projects, its top edge where (3.0, 0, 1.0 m above the ground) does, within 1 px."""
    pytest.importorskip("mujoco")
    from badgr_sim import world as W
    from badgr_sim.simulator import SimConfig, Simulator
    cfg = SimConfig()
    cfg.camera_width, cfg.camera_height = 640, 480
    sim = Simulator(W.generate("wall", 0), cfg)
    try:
        sim.reset_pose(0.0, 0.0, 0.0)
        for _ in range(20):                          # settle on the wheels at rest
            sim.step((0.0, 0.0))
        img = sim.render()
        fx, fy, cx, cy = sim.camera_intrinsics()
    finally:
        sim.close()
    k = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
    uv, _ = P.project([[3.0, 0.0, -0.098], [3.0, 0.0, 1.0 - 0.098]], k, D, P.SIM_CAMERA)
    col = img[:, 320].astype(int)
    edges = np.argsort(np.abs(np.diff(col, axis=0)).sum(1))[-2:]   # the two strongest changes down the column
    # a change between rows i and i + 1 lies at i + 1 in the renderer's pixel coordinates (cx = width / 2:
    # pixel i spans [i, i + 1))
    assert sorted(edges + 1.0) == pytest.approx(sorted(uv[:, 1]), abs=1.0)


def test_plan_frames_script_on_a_bag(tmp_path):
    """plan_frames on a bag of 5 camera images, their CameraInfo and 5 straight plans (1 s apart):
    one frame every 2 s -> the plans at 1, 3 and 5 s, each with the path on the centre column."""
    rosbag = pytest.importorskip("rosbag")
    msgs = pytest.importorskip("badgr_msgs.msg")
    import os
    import rospy
    from sensor_msgs.msg import CameraInfo, Image
    from badgr_eval import plan_frames as mod
    bag = str(tmp_path / "run.bag")
    with rosbag.Bag(bag, "w") as b:
        info = CameraInfo(height=120, width=160, K=K.ravel().tolist(), D=[0.0] * 5)
        b.write("/camera/camera_info", info, rospy.Time(1))
        for k in range(1, 6):
            t = rospy.Time(k)
            im = Image(height=120, width=160, encoding="rgb8", step=480, data=bytes(120 * 160 * 3))
            im.header.stamp = t
            b.write("/camera/image_raw", im, t)
            plan = msgs.Plan(position_x_m=[float(i + 1) for i in range(8)], position_y_m=[0.0] * 8)
            plan.header.stamp = t
            b.write("/planner/plan", plan, t + rospy.Duration(0.05))
    got = mod.frames(bag, every_s=2.0)
    assert [t for t, _ in got] == [1.0, 3.0, 5.0]
    v1 = 60 + 60 * math.tan(math.atan(H / 0.75) - TH)          # the first step's dot (see above)
    assert all(im[int(round(v1)), 80].any() for _, im in got)
    assert mod.main([bag, "--out", str(tmp_path / "f")]) == 0
    assert sorted(os.listdir(str(tmp_path / "f"))) == ["frame_0000001.00.png", "frame_0000003.00.png",
                                                       "frame_0000005.00.png", "montage.png"]
