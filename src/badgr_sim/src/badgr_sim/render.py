"""Pictures of a world: a top-down map of terrain classes and obstacles, and front-camera frames (and the
PNG files of both that render_world writes)."""
import math
import os

import numpy as np

from . import model as M
from . import world as W

MAP_COLORS = {W.CONCRETE: (170, 168, 160), W.GRASS: (70, 140, 50), W.TALL_GRASS: (190, 200, 80),
              W.THICK_GRASS: (30, 80, 25), W.DIRT: (140, 110, 75)}
OBSTACLE_COLORS = {"building": (150, 70, 60), "wall": (90, 90, 95), "bush": (20, 110, 40),
                   "pole": (20, 20, 20), "tree": (100, 60, 20), "rock": (120, 120, 130)}


def top_down_map(world, px_per_m=12, terrain=None):
    """RGB uint8 image, north up: terrain classes as colours, obstacles drawn on top, the start pose as a
    red arrow, tall-grass tufts as yellow dots. 1 px = 1/px_per_m m."""
    import cv2
    if terrain is None:
        terrain = W.terrain_map(world)
    sx, sy = world["size_m"]
    w, h = int(sx * px_per_m), int(sy * px_per_m)
    ny, nx = terrain.shape
    jj = np.clip(((np.arange(w) + 0.5) / px_per_m) / world["resolution_m"], 0, nx - 1).astype(int)
    ii = np.clip(((np.arange(h) + 0.5) / px_per_m) / world["resolution_m"], 0, ny - 1).astype(int)
    cls = terrain[ii[:, None], jj[None, :]]
    img = np.zeros((h, w, 3), np.uint8)
    for cid, rgb in MAP_COLORS.items():
        img[cls == cid] = rgb
    img = np.ascontiguousarray(img[::-1])

    def px(x, y):
        return int(round((x + sx / 2) * px_per_m)), int(round((sy / 2 - y) * px_per_m))
    for x, y, r, _ in W.tall_grass_tufts(world):
        cv2.circle(img, px(x, y), max(1, int(r * px_per_m)), (230, 230, 60), -1)
    for o in world["obstacles"]:
        color = OBSTACLE_COLORS.get(o.get("kind"), (60, 60, 60))
        x, y = o["pos"][0], o["pos"][1]
        if o["shape"] == "box":
            c, s = math.cos(o["yaw"]), math.sin(o["yaw"])
            hx, hy = o["size"][0], o["size"][1]
            corners = ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))
            pts = [px(x + c * a - s * b, y + s * a + c * b) for a, b in corners]
            cv2.fillPoly(img, [np.array(pts, np.int32)], color)
        elif o["shape"] == "cylinder":
            cv2.circle(img, px(x, y), max(1, int(round(o["size"][0] * px_per_m))), color, -1)
        else:
            axes = (max(1, int(o["size"][0] * px_per_m)), max(1, int(o["size"][1] * px_per_m)))
            cv2.ellipse(img, px(x, y), axes, -math.degrees(o["yaw"]), 0, 360, color, -1)
    st = world["start"]
    p0 = px(st["x"], st["y"])
    p1 = px(st["x"] + 1.5 * math.cos(st["yaw"]), st["y"] + 1.5 * math.sin(st["yaw"]))
    cv2.arrowedLine(img, p0, p1, (230, 20, 20), 2, tipLength=0.35)
    return img


def camera_frames(sim, n=3, drive_s=2.0, cmd=(1.0, 0.3)):
    """n front-camera frames, one every drive_s seconds while driving ``cmd`` from the current pose."""
    frames = [sim.render()]
    steps = int(round(drive_s / sim.control_period_s))
    for _ in range(n - 1):
        for _ in range(steps):
            sim.step(cmd)
        frames.append(sim.render())
    return frames


def feature_views(sim, distance_m=1.5):
    """Camera frames from poses that look at the world's features: the start pose, then (where the world has
    them) the first tall-grass patch, thick-grass region and bumpy-grass region, each seen from distance_m
    outside its edge. Returns a list of (label, rgb)."""
    world = sim.world
    views = [("start", (world["start"]["x"], world["start"]["y"], world["start"]["yaw"]))]
    regions = world["terrain"].get("regions", [])
    for label, cls in (("tall grass", "tall_grass"), ("thick grass", "thick_grass"), ("grass", "grass")):
        for r in regions:
            if r["class"] != cls or r["shape"] != "circle":
                continue
            cx, cy = r["center"]
            pose = None
            for k in range(16):
                a = 2 * math.pi * k / 16
                x = cx + (r["radius"] + distance_m) * math.cos(a)
                y = cy + (r["radius"] + distance_m) * math.sin(a)
                if W.is_free(world, x, y, terrain=sim.terrain):
                    pose = (x, y, math.atan2(cy - y, cx - x))
                    break
            if pose:
                views.append((label, pose))
                break
    out = []
    for label, pose in views:
        sim.reset_pose(*pose)
        for _ in range(20):
            sim.step((0.0, 0.0))
        out.append((label, sim.render()))
    return out


def legend():
    """(name, rgb) pairs of the map colours."""
    items = [(W.TERRAIN_NAMES[k], v) for k, v in MAP_COLORS.items()]
    items += [(k, v) for k, v in OBSTACLE_COLORS.items()]
    items += [("tall-grass tuft", (230, 230, 60)), ("start pose", (230, 20, 20))]
    return items


def write_pictures(world, out_dir, noise_seed=0, px_per_m=12.0, frames=3, width=160, height=120, drive_s=2.0,
                   features=False, save_yaml=False):
    """Write <out_dir>/map_<name>_<seed>.png (top_down_map) and camera_<name>_<seed>.png (the frames side
    by side: ``frames`` of them driving ``drive_s`` s apart, or feature_views with ``features``) of a world,
    and with ``save_yaml`` world_<name>_<seed>.yaml; ``noise_seed``: the simulator's (SimConfig.seed).
    Returns the paths written, in that order."""
    import cv2
    from .simulator import SimConfig, Simulator
    os.makedirs(out_dir, exist_ok=True)
    tag = "%s_%d" % (world["name"], world["seed"])
    sim = Simulator(world, SimConfig(seed=noise_seed, camera_width=width, camera_height=height))
    try:
        map_path = os.path.join(out_dir, "map_%s.png" % tag)
        cv2.imwrite(map_path, top_down_map(world, px_per_m, sim.terrain)[:, :, ::-1])
        if features:
            images = [rgb for _, rgb in feature_views(sim)]
        else:
            images = camera_frames(sim, frames, drive_s)
        cam_path = os.path.join(out_dir, "camera_%s.png" % tag)
        cv2.imwrite(cam_path, np.concatenate(images, axis=1)[:, :, ::-1])
    finally:
        sim.close()
    paths = [map_path, cam_path]
    if save_yaml:
        paths.append(os.path.join(out_dir, "world_%s.yaml" % tag))
        W.save(world, paths[-1])
    return paths


__all__ = ["top_down_map", "camera_frames", "feature_views", "legend", "write_pictures", "M"]
