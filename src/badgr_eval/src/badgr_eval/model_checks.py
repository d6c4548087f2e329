"""Closed-form checks of a trained model against the simulator's ground truth (evaluation only).

`arc_check` renders the camera frame (the model's camera, from its model.json) of a robot driving straight in
a world, then, for each constant command (v, w) held for the model's horizon, drives the simulator from that
same state and compares the model's predicted positions, collision and bumpiness with what the robot actually
did (ground-truth pose, contact, terrain). The simulator is deterministic for a given world, noise seed and
command sequence, so each arc starts from the identical state. Beside the ground truth it reports the robot's
own odometry (`odometry/filtered`: wheel speed and gyro yaw rate, integrated), which is what the dataset's
position labels come from: in a skid-steer turn the body slips sideways (about 15 degrees at 1 rad/s in
badgr_sim), which wheel odometry cannot see, so the two differ most for hard turns.
"""
import math
import os

import numpy as np

DT_S = 0.25
#: the export's bumpy threshold [rad/s] of every committed generate plan
#: (badgr_learning config/generate_*.yaml)
BUMPY_THRESHOLD_RADPS = 0.12


def model_meta(model_path):
    """The model's contract: the model.json beside ``model_path`` (whatever the .pt is called, as the planner
    reads it), checked to be a badgr model. Its horizon and image size are what the checks feed the model."""
    from badgr_learning.model import load_metadata_checked
    return load_metadata_checked(os.path.join(os.path.dirname(os.path.abspath(model_path)), 'model.json'), {})


def image_hw(meta):
    """(height, width) [px] of the model's input image, from its model.json."""
    return int(meta['image_height']), int(meta['image_width'])


def constant_commands(n, planner):
    """``n`` constant commands [(v, w), ...]: the planner's fixed speed (fixed_linear_mps) and w evenly over
    its yaw-rate limits (angular_min_radps .. angular_max_radps, low to high); ``planner`` is its config
    (badgr_eval.experiment.planner_defaults(), with any overrides)."""
    v = float(planner['fixed_linear_mps'])
    ws = np.linspace(float(planner['angular_min_radps']), float(planner['angular_max_radps']), n)
    return [(v, float(w)) for w in ws]


def _robot_frame(p0, yaw0, p):
    c, s = math.cos(-yaw0), math.sin(-yaw0)
    d = np.asarray(p) - p0
    return np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])


def tree_world(x, y, base='concrete'):
    """The 20 x 20 m `empty` test world on ground `base` with one tree trunk (a cylinder of r 0.25 m, the
    first tree of offroad_dense seed 103) at (x, y): a scene that is its own mirror image about y = 0 when
    the trunk is moved to -y."""
    import copy
    from badgr_sim import world as W
    w = W.from_spec('empty', 0)
    w['terrain']['base'] = base
    trees = [o for o in W.generate('offroad_dense', 103)['obstacles'] if o['kind'] == 'tree']
    tree = copy.deepcopy(trees[0])
    tree['pos'][0], tree['pos'][1], tree['name'] = float(x), float(y), 'tree'
    w['obstacles'].append(tree)
    return w


def sim_config(meta):
    """badgr_sim's SimConfig with the camera a model was trained on (``meta``: its model.json; pinhole
    without a camera): a fisheye model judged on pinhole frames says nothing about how it drives."""
    from badgr_learning.model import model_camera
    from badgr_sim.simulator import SimConfig
    cam = model_camera(meta)
    cfg = SimConfig()
    cfg.camera_model = cam['model']
    if 'fov_deg' in cam and cam['model'] == 'fisheye':
        cfg.camera_fisheye_fov_deg = cam['fov_deg']
    elif 'fov_deg' in cam:  # pinhole: SimConfig's field of view is the vertical one
        half = math.tan(math.radians(cam['fov_deg']) / 2.0) * cfg.camera_height / cfg.camera_width
        cfg.camera_fovy_deg = math.degrees(2.0 * math.atan(half))
    return cfg


class BumpinessLabels:
    """The dataset's bumpy label of each 0.25-s step of an arc, from the simulator's IMU: generate's own
    detectors (badgr_drivers' bumpiness labeller, config/detectors.yaml, the sim robot profile) fed every IMU
    sample as the nodelet is, and each step labelled as the export labels it (badgr_learning.labels:
    the mean angular speed of the messages published in the step, the one in effect when none fell in it,
    bumpy above ``threshold_radps``, the export's bumpy_threshold_radps of the generate plans)."""

    def __init__(self, threshold_radps=BUMPY_THRESHOLD_RADPS):
        from badgr_learning.generate.detectors import RunDetectors
        from badgr_learning.profile import load_profile
        self.threshold_radps = float(threshold_radps)
        self.stamps, self.values = [], []   # each published message: stamp [s]; (angular speed, bumpy flag)
        self.detectors = RunDetectors(None, load_profile('sim'), on_collision=None, on_bumpiness=self._on)

    def _on(self, stamp_s, angular_speed_radps, bumpy):
        self.stamps.append(stamp_s)
        self.values.append((angular_speed_radps, float(bumpy)))

    def add(self, readings):
        for i in readings.imu:
            self.detectors.imu_sample(i.stamp, i.linear_acceleration, i.angular_velocity)

    def labels(self, t0_s, steps, dt_s=DT_S):
        """Per step k over [t0 + k dt, t0 + (k + 1) dt): (mean angular speed [rad/s], bumpy); NaN and None
        before the labeller's first message."""
        from badgr_learning.labels import bumpiness_per_step
        t = np.asarray(self.stamps, float)   # published in the order of the IMU samples' sim time
        v = np.asarray(self.values, float).reshape(-1, 2)
        figure, bumpy = bumpiness_per_step(t, v, t0_s + dt_s * np.arange(steps), dt_s, self.threshold_radps)
        return [(float(m), bool(b) if np.isfinite(m) else None) for m, b in zip(figure, bumpy)]


def drive_arc(world, start, command, horizon, warm_s=1.5, warm_cmd=(0.8, 0.0), noise_seed=0, config=None,
              bumpiness=False, frame_pose=False):
    """(frame uint8 [h, w, 3], true positions [horizon, 2] in the robot frame, any contact, terrains,
    odometry positions [horizon, 2] in the robot frame), and with ``bumpiness`` a further item: each step's
    (mean angular speed, bumpy label) by the project's labeller (BumpinessLabels); with ``frame_pose`` a
    last one: the true pose (x, y, yaw) in the world when the frame was rendered (the robot frame's origin).

    The robot starts at rest at ``start`` (x, y, yaw), drives ``warm_cmd`` for ``warm_s`` (so it is moving,
    as when planning), the frame is rendered, then ``command`` is held for ``horizon`` steps of 0.25 s.
    """
    from badgr_sim.sensors import quat_yaw
    from badgr_sim.simulator import SimConfig, Simulator
    cfg = config or SimConfig()
    cfg.seed = noise_seed
    sim = Simulator(world, cfg)
    bump = BumpinessLabels() if bumpiness else None
    try:
        sim.reset_pose(*start)
        per_s = int(round(1.0 / sim.control_period_s))
        odom = None
        for _ in range(int(round(warm_s * per_s))):
            out = sim.step(warm_cmd)
            odom = out.odom[-1] if out.odom else odom
            if bump:
                bump.add(out)
        frame = sim.render()
        o0, oyaw0 = np.array([odom.x, odom.y]), odom.yaw
        g0 = sim.ground_truth()
        p0, yaw0 = np.asarray(g0.position[:2]), quat_yaw(g0.orientation_wxyz)
        t0 = sim.time
        per_step = int(round(DT_S * per_s))
        pts, contact, terrains, opts = [], False, [], []
        for k in range(horizon * per_step):
            out = sim.step(command)
            odom = out.odom[-1] if out.odom else odom
            if bump:
                bump.add(out)
            g = sim.ground_truth()
            contact = contact or bool(g.in_contact)
            if (k + 1) % per_step == 0:
                pts.append(_robot_frame(p0, yaw0, g.position[:2]))
                opts.append(_robot_frame(o0, oyaw0, (odom.x, odom.y)))
                terrains.append(int(g.terrain))
        arc = (frame, np.array(pts), contact, terrains, np.array(opts))
        arc += (bump.labels(t0, horizon),) if bump else ()
        return arc + ((float(p0[0]), float(p0[1]), float(yaw0)),) if frame_pose else arc
    finally:
        sim.close()


def predict(model, frame, commands, meta):
    """Model outputs for constant commands [(v, w), ...] held for the model's horizon on one frame resized to
    its image size (``meta``: its model.json): (collision [K, H], bumpy [K, H], position [K, H, 2])."""
    import cv2
    import torch
    h, w = image_hw(meta)
    horizon = int(meta['horizon'])
    small = cv2.resize(frame, (w, h), interpolation=cv2.INTER_AREA)
    img = torch.from_numpy(np.ascontiguousarray(small)).unsqueeze(0)
    acts = torch.tensor([[list(c)] * horizon for c in commands], dtype=torch.float32)
    with torch.no_grad():
        coll, bump, pos = model(img, acts)
    return coll.numpy(), bump.numpy(), pos.numpy()


def arc_check(model, world, start, commands, meta, **kw):
    """Per command held for the model's horizon (``meta``: its model.json): true (ground truth), odometry and
    predicted positions per step and at the end [m, robot frame], collision max, bumpy mean beside the true
    share of bumpy steps (``bumpy_true``, BumpinessLabels), terrain and contact; the frame from the model's
    camera (sim_config). ``kw``: drive_arc's warm-up and noise options."""
    rows = []
    kw.setdefault('config', sim_config(meta))
    truths = [drive_arc(world, start, c, int(meta['horizon']), bumpiness=True, **kw) for c in commands]
    frames = truths[0][0]
    coll, bump, pos = predict(model, frames, commands, meta)
    for k, c in enumerate(commands):
        _, true, contact, terrains, odom, labels = truths[k]
        known = [b for _, b in labels if b is not None]
        rows.append({'command': list(c), 'true_end': true[-1].tolist(), 'odom_end': odom[-1].tolist(),
                     'pred_end': pos[k, -1].tolist(),
                     'true': true.tolist(), 'odom': odom.tolist(), 'pred': pos[k].tolist(),
                     'collision_max': float(coll[k].max()), 'bumpy_mean': float(bump[k].mean()),
                     'bumpy_true': float(np.mean(known)) if known else None,
                     'contact': contact, 'terrains': terrains})
    return rows


def pass_check(model, meta, yaw_rates=(0.0, -0.5, 0.5), offsets_m=(0.3, 0.4, 0.5, 0.6, 0.8), step=None,
               speed_mps=0.8, base='dirt', warm_s=0.5):
    """Does the collision head know the clearance when the robot passes beside an obstacle? Per yaw rate:
    the arc of (speed, yaw rate) held for the model's horizon in the empty world (``base`` ground), from
    (-0.4, 0) heading +x after a straight warm-up; a tree trunk (tree_world) put beside the arc's point at
    ``step`` (default the horizon's middle), ``offset`` metres off it to the left or right of the direction
    of travel there; the same arc driven again past it. Rows {'yaw_rate', 'side' (left | right),
    'turn_side' (inside | outside of the turn; '-' straight), 'offset_m', 'contact' (ground truth),
    'collision_max' (the model, on the frame before the arc)}."""
    from badgr_sim import world as W
    horizon = int(meta['horizon'])
    step = horizon // 2 if step is None else int(step)
    if not 1 <= step < horizon - 1:
        raise ValueError('step %d: between 1 and the horizon - 2 (%d)' % (step, horizon - 2))
    config = sim_config(meta)
    empty = W.from_spec('empty', 0)
    empty['terrain']['base'] = base
    start = (-0.4, 0.0, 0.0)
    rows = []
    for w in yaw_rates:
        cmd = (float(speed_mps), float(w))
        arc = drive_arc(empty, start, cmd, horizon, warm_s=warm_s, warm_cmd=(cmd[0], 0.0), config=config,
                        frame_pose=True)
        true, (x0, y0, yaw0) = arc[1], arc[-1]
        t = true[step + 1] - true[step - 1]
        left = np.array([-t[1], t[0]]) / np.linalg.norm(t)
        for side, sign in (('left', 1.0), ('right', -1.0)):
            turn_side = '-' if abs(w) < 1e-9 else ('inside' if sign * w > 0 else 'outside')
            for off in offsets_m:
                q = true[step] + sign * float(off) * left     # in the robot frame at the frame
                c, s = math.cos(yaw0), math.sin(yaw0)
                world = tree_world(x0 + c * q[0] - s * q[1], y0 + s * q[0] + c * q[1], base=base)
                r = arc_check(model, world, start, [cmd], meta, warm_s=warm_s, warm_cmd=(cmd[0], 0.0))[0]
                rows.append({'yaw_rate': float(w), 'side': side, 'turn_side': turn_side,
                             'offset_m': float(off), 'contact': bool(r['contact']),
                             'collision_max': float(r['collision_max'])})
    return rows


def edge_check(model, world, meta, offset_m=0.8, commands=None, late_steps=4):
    """Does the bumpy head depend on the actions where they decide the terrain? On `grass_concrete` (concrete
    for x < 0, grass for x >= 0) the robot drives north 0.8 m from the edge, once on concrete (x = -offset,
    grass on its right) and once on grass (x = +offset, concrete on its left), from y = -4 m. Per command
    (default 0.8 m/s at -1 .. 1 rad/s) and side: the ground truth's terrain over the last ``late_steps`` steps
    of the horizon and the predicted bumpy mean there. Returns {'concrete': rows, 'grass': rows}, each row
    {'command', 'late_terrains', 'late_bumpy', 'crosses'} (crosses: the late steps are on the other
    terrain than the start)."""
    from badgr_sim import world as W
    commands = commands or [(0.8, w) for w in (-1.0, -0.5, 0.0, 0.5, 1.0)]
    out = {}
    config = sim_config(meta)
    for side, x, own in (('concrete', -offset_m, W.CONCRETE), ('grass', offset_m, W.GRASS)):
        rows = []
        truths = [drive_arc(world, (x, -4.0, math.pi / 2), c, int(meta['horizon']), warm_s=0.5,
                            config=config) for c in commands]
        _, bump, _ = predict(model, truths[0][0], commands, meta)
        for k, c in enumerate(commands):
            late = truths[k][3][-late_steps:]
            rows.append({'command': list(c), 'late_terrains': late,
                         'late_bumpy': float(bump[k, -late_steps:].mean()),
                         'crosses': all(t != own for t in late)})
        out[side] = rows
    return out
