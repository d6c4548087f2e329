"""The planned future path drawn into the onboard camera image (like the paper's Fig. 10).

ROS-free (numpy, OpenCV): used by offline figure scripts (frames and Plan messages read from records or
bags) and by the `plan_image` node (nodes/plan_image), which publishes the annotated image for RViz.

Frames (REP 103 / 105): the plan's positions are in base_link at plan time (x forward, y left, metres);
they lie on the ground, ``ground_z_m`` below base_link (the simulated Jackal: base_link at axle height,
wheel radius 0.098 m). The camera's pose on the robot is the robot profile's ``camera`` block (x_m, y_m,
z_m, pitch_rad: pitched down by pitch_rad; badgr_drivers/config/robots/<robot>.yaml), the same as the sim's
static transform base_link -> camera_link (badgr_sim simulator.sensor_frames); the optical frame has z
forward, x right, y down. Intrinsics K and distortion D come from sensor_msgs/CameraInfo (K row-major 3x3, D).
Projection is cv2.projectPoints with the pose as (rvec, tvec).
"""
import math

import numpy as np

#: the simulated Jackal (badgr_drivers/config/robots/sim.yaml camera block; badgr_sim model.py CAMERA_POS,
#: CAMERA_PITCH_DEG)
SIM_CAMERA = {"x_m": 0.25, "y_m": 0.0, "z_m": 0.14, "pitch_rad": math.radians(8.0)}
#: the ground below base_link of the simulated Jackal (base_link at axle height: the wheel radius) [m]
SIM_GROUND_Z_M = -0.098
#: points closer than this in front of the camera are clipped (a path starts below and behind the lens) [m]
NEAR_M = 0.05


def camera_rotation(camera):
    """R (3x3) taking base_link vectors into the camera's optical frame."""
    p = float(camera.get("pitch_rad", 0.0))
    yaw = float(camera.get("yaw_rad", 0.0))
    # camera_link in base_link: yaw about z, then pitch about the new y (positive pitch looks down)
    rz = np.array([[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0],
                   [0.0, 0.0, 1.0]])
    ry = np.array([[math.cos(p), 0.0, math.sin(p)], [0.0, 1.0, 0.0], [-math.sin(p), 0.0, math.cos(p)]])
    link_in_base = rz @ ry
    # optical axes from camera_link's: z_opt = x_link, x_opt = -y_link, y_opt = -z_link
    opt_from_link = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])
    return opt_from_link @ link_in_base.T


def camera_pose(camera):
    """(rvec, tvec) for cv2.projectPoints: p_optical = R p_base + t."""
    import cv2
    R = camera_rotation(camera)
    c = np.array([camera.get("x_m", 0.0), camera.get("y_m", 0.0), camera.get("z_m", 0.0)], np.float64)
    rvec, _ = cv2.Rodrigues(R)
    return rvec, -R @ c


def intrinsics(camera_info):
    """(K 3x3, D) from a sensor_msgs/CameraInfo (or anything with K and D sequences)."""
    K = np.asarray(camera_info.K, np.float64).reshape(3, 3)
    D = np.asarray(camera_info.D if len(camera_info.D) else [0.0] * 5, np.float64)
    return K, D


def project(points_base, K, D, camera):
    """Pixels (N x 2, float) of 3-D points in base_link (N x 3) and a mask of those in front of the camera
    (more than NEAR_M along its optical axis); pixels of the others are NaN."""
    import cv2
    pts = np.asarray(points_base, np.float64).reshape(-1, 3)
    rvec, tvec = camera_pose(camera)
    z = (camera_rotation(camera) @ pts.T).T[:, 2] + tvec[2]
    front = z > NEAR_M
    uv = np.full((len(pts), 2), np.nan)
    if front.any():
        img, _ = cv2.projectPoints(pts[front], rvec, tvec, np.asarray(K, np.float64),
                                   np.asarray(D, np.float64))
        uv[front] = img.reshape(-1, 2)
    return uv, front


def ground_path(x, y, ground_z_m=SIM_GROUND_Z_M, step_m=0.05):
    """The plan's positions as 3-D ground points in base_link from the robot (0, 0) on, densified to
    ``step_m`` (so the drawn curve follows the ground, not chords between the 0.25 s steps). Returns
    (points N x 3, step index per point: the points between position k-1 (the robot for k = 0) and
    position k belong to step k)."""
    xy = np.vstack([[0.0, 0.0], np.stack([np.asarray(x, np.float64), np.asarray(y, np.float64)], 1)])
    out, steps = [xy[:1]], [0]
    for k, (a, b) in enumerate(zip(xy[:-1], xy[1:])):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / step_m)))
        t = np.arange(1, n + 1)[:, None] / n
        out.append(a + t * (b - a))
        steps += [k] * n
    xy = np.vstack(out)
    return np.hstack([xy, np.full((len(xy), 1), float(ground_z_m))]), np.asarray(steps)


def _colour(p):
    """RGB from green (0) through yellow to red (1)."""
    p = float(np.clip(p, 0.0, 1.0))
    return (int(round(255 * min(1.0, 2 * p))), int(round(255 * min(1.0, 2 * (1 - p)))), 0)


def draw_plan(image, x, y, K, D, camera=None, collision_prob=None, bumpy_prob=None,
              ground_z_m=SIM_GROUND_Z_M, thickness=None, copy=True):
    """The planned path drawn into an RGB image (H x W x 3 uint8): a line on the ground coloured by the
    predicted collision probability of each step (green 0 .. red 1), a dot at each predicted position
    (ringed in blue where bumpy_prob > 0.5). Returns the image (a copy unless copy=False)."""
    import cv2
    camera = camera or SIM_CAMERA
    img = np.ascontiguousarray(image.copy() if copy else image)
    h, w = img.shape[:2]
    th = thickness or max(1, int(round(min(h, w) / 60)))
    n = len(x)
    coll = np.zeros(n) if collision_prob is None else np.asarray(collision_prob, np.float64)
    bumpy = np.zeros(n) if bumpy_prob is None else np.asarray(bumpy_prob, np.float64)
    pts, seg = ground_path(x, y, ground_z_m)
    uv, front = project(pts, K, D, camera)
    shift = 4                                  # sub-pixel drawing: coordinates x 16
    for i in range(1, len(pts)):
        if front[i] and front[i - 1]:
            a = tuple(int(round(v * (1 << shift))) for v in uv[i - 1])
            b = tuple(int(round(v * (1 << shift))) for v in uv[i])
            cv2.line(img, a, b, _colour(coll[seg[i]]), th, cv2.LINE_AA, shift)
    steps = np.stack([np.asarray(x, np.float64), np.asarray(y, np.float64), np.full(n, float(ground_z_m))], 1)
    uv_steps, front_steps = project(steps, K, D, camera)
    r = th
    for i in range(n):
        if front_steps[i]:
            c = tuple(int(round(v * (1 << shift))) for v in uv_steps[i])
            cv2.circle(img, c, r << shift, _colour(coll[i]), -1, cv2.LINE_AA, shift)
            if bumpy[i] > 0.5:
                cv2.circle(img, c, (r + 1) << shift, (0, 90, 255), max(1, th // 2), cv2.LINE_AA, shift)
    return img


def draw_plan_msg(image, plan, camera_info, camera=None, ground_z_m=SIM_GROUND_Z_M):
    """draw_plan from a badgr_msgs/Plan and a sensor_msgs/CameraInfo."""
    K, D = intrinsics(camera_info)
    return draw_plan(image, list(plan.position_x_m), list(plan.position_y_m), K, D, camera,
                     collision_prob=list(plan.collision_prob) or None,
                     bumpy_prob=list(plan.bumpy_prob) or None,
                     ground_z_m=ground_z_m)
