"""World descriptions for the simulated Jackal: generation from (type, seed), YAML load/save, terrain maps.

A world is a plain dictionary (so it round-trips through YAML unchanged):

    name, type, seed          identification; ``seed`` also drives the heightfield noise and grass tufts
    size_m: [sx, sy]          extent of the ground, centred on the world origin (x east, y north) [m]
    resolution_m              heightfield / terrain-map cell size [m]
    start: {x, y, yaw}        free start pose of base_link [m, m, rad]
    terrain:
      base: <class>           terrain class of the whole ground before regions are painted
      regions: [...]          painted in order; each {class, shape: box|circle, center: [x, y],
                              size: [sx, sy] (box, full lengths) | radius (circle), yaw (box, rad)}
      roughness_m: {class: amplitude}   heightfield noise amplitude per class [m]
    obstacles: [...]          solid geoms: {name, kind, shape: box|cylinder|ellipsoid, pos: [x, y, z],
                              size: MuJoCo half sizes, yaw, rgba}
    tall_grass: [...]         traversable patches seen by the LIDAR: {shape, center, size|radius, yaw,
                              spacing_m, height_m}; tufts are placed from (seed, patch index)

Terrain classes match badgr_msgs/SimGroundTruth TERRAIN_*.
"""
import math
import os

import numpy as np
import yaml

CONCRETE, GRASS, TALL_GRASS, THICK_GRASS, DIRT = 0, 1, 2, 3, 4
TERRAIN_IDS = {"concrete": CONCRETE, "grass": GRASS, "tall_grass": TALL_GRASS,
               "thick_grass": THICK_GRASS, "dirt": DIRT}
TERRAIN_NAMES = {v: k for k, v in TERRAIN_IDS.items()}

#: default heightfield noise amplitude per terrain class [m]
DEFAULT_ROUGHNESS_M = {"concrete": 0.0, "grass": 0.02, "tall_grass": 0.006, "thick_grass": 0.008,
                       "dirt": 0.006}

TEST_WORLDS = ("empty", "wall", "tall_grass", "grass_concrete", "thick_grass", "paved_v")
GENERATED_WORLDS = ("urban", "offroad", "offroad_dense", "offroad_thick", "offroad_forest")
WORLD_TYPES = GENERATED_WORLDS + TEST_WORLDS

#: half-diagonal of the robot footprint (0.508 x 0.430 m) plus a margin, used for free-pose checks [m]
ROBOT_RADIUS_M = 0.34

WALL_RGBA = [0.62, 0.60, 0.58, 1.0]


class WorldError(ValueError):
    """A world description that cannot be built."""


def _box(name, kind, x, y, hx, hy, hz, yaw=0.0, rgba=None, z=None):
    return {"name": name, "kind": kind, "shape": "box",
            "pos": [float(x), float(y), float(hz if z is None else z)],
            "size": [float(hx), float(hy), float(hz)], "yaw": float(yaw), "rgba": list(rgba or WALL_RGBA)}


def _cyl(name, kind, x, y, r, hz, rgba):
    return {"name": name, "kind": kind, "shape": "cylinder", "pos": [float(x), float(y), float(hz)],
            "size": [float(r), float(hz)], "yaw": 0.0, "rgba": list(rgba)}


def _ell(name, kind, x, y, rx, ry, rz, z, yaw, rgba):
    return {"name": name, "kind": kind, "shape": "ellipsoid", "pos": [float(x), float(y), float(z)],
            "size": [float(rx), float(ry), float(rz)], "yaw": float(yaw), "rgba": list(rgba)}


def _perimeter(sx, sy, height=1.0, thick=0.2):
    hx, hy = sx / 2.0, sy / 2.0
    return [
        _box("perimeter_n", "wall", 0.0, hy + thick / 2, hx + thick, thick / 2, height / 2),
        _box("perimeter_s", "wall", 0.0, -hy - thick / 2, hx + thick, thick / 2, height / 2),
        _box("perimeter_e", "wall", hx + thick / 2, 0.0, thick / 2, hy, height / 2),
        _box("perimeter_w", "wall", -hx - thick / 2, 0.0, thick / 2, hy, height / 2),
    ]


def _base_world(name, seed, size, base, resolution=0.1):
    return {"name": name, "type": name, "seed": int(seed), "size_m": [float(size[0]), float(size[1])],
            "resolution_m": float(resolution), "start": {"x": 0.0, "y": 0.0, "yaw": 0.0},
            "terrain": {"base": base, "regions": [], "roughness_m": dict(DEFAULT_ROUGHNESS_M)},
            "obstacles": _perimeter(*size), "tall_grass": []}


# ---------------------------------------------------------------------------------------------- test worlds
def _test_world(kind, seed):
    """Small worlds for other packages' tests. The robot starts at the origin facing +x (east)."""
    if kind == "empty":
        w = _base_world("empty", seed, (20.0, 20.0), "concrete")
    elif kind == "wall":
        # A 0.2 m thick, 1 m high wall whose near face is 3.0 m ahead of base_link (x = 3.0 .. 3.2 m),
        # spanning y = -3 .. 3 m; the chassis front is 0.254 m ahead of base_link, so 2.746 m of free travel.
        w = _base_world("wall", seed, (12.0, 12.0), "concrete")
        w["obstacles"].append(_box("wall", "wall", 3.1, 0.0, 0.1, 3.0, 0.5))
    elif kind == "tall_grass":
        # A tall-grass band from x = 3.0 to 4.0 m (y = -3 .. 3 m), then free concrete up to the wall at 8 m.
        w = _base_world("tall_grass", seed, (16.0, 12.0), "concrete")
        w["tall_grass"].append({"shape": "box", "center": [3.5, 0.0], "size": [1.0, 6.0], "yaw": 0.0,
                                "spacing_m": 0.25, "height_m": 0.7})
        w["terrain"]["regions"].append({"class": "tall_grass", "shape": "box", "center": [3.5, 0.0],
                                        "size": [1.0, 6.0], "yaw": 0.0})
    elif kind == "grass_concrete":
        # Concrete for x < 0, bumpy grass for x >= 0; x in [-12, 12], y in [-5, 5]; start at (-6, 0).
        w = _base_world("grass_concrete", seed, (24.0, 10.0), "concrete")
        w["terrain"]["regions"].append({"class": "grass", "shape": "box", "center": [6.0, 0.0],
                                        "size": [12.0, 10.0], "yaw": 0.0})
        w["start"] = {"x": -6.0, "y": 0.0, "yaw": 0.0}
    elif kind == "thick_grass":
        # Thick grass from x = 2.0 to 6.0 m (y = -4 .. 4 m); concrete elsewhere.
        w = _base_world("thick_grass", seed, (16.0, 12.0), "concrete")
        w["terrain"]["regions"].append({"class": "thick_grass", "shape": "box", "center": [4.0, 0.0],
                                        "size": [4.0, 8.0], "yaw": 0.0})
    elif kind == "paved_v":
        w = _paved_v(seed)
    else:
        raise WorldError("unknown test world %r" % kind)
    return w


#: paved_v's layout (doc/experiments.md, "The rostest world"): start and goal on the x axis, each leg of the V
#: a concrete box this wide at +-PAVED_V_YAW_RAD, reaching this far behind the start and past the goal
PAVED_V_HALF_SPAN_M = 8.0
PAVED_V_YAW_RAD = math.pi / 6
PAVED_V_WIDTH_M = 2.5
PAVED_V_OVERHANG_M = 1.5


def _paved_v(seed):
    """A 24 x 14 m bumpy-grass world with a paved V: from the start (-8, 0), facing along the first leg
    (30 deg), to the goal (8, 0) by way of the apex (0, 8 tan 30 deg = 4.62); no obstacles but the perimeter.
    Each leg is a 2.5 m wide concrete box on the line from its end point to the apex, 1.5 m longer than that
    at the end point and 1.25 tan 30 deg = 0.72 m longer past the apex, where its outer corner meets the other
    leg's (a mitred V). The paved route along the centre lines is 2 x 8 / cos 30 deg = 18.48 m, 2 / sqrt(3) =
    1.155 times the 16 m straight line, which crosses 11 m of grass (|x| < 8 - 1.25 / sin 30 deg = 5.5 m)."""
    w = _base_world("paved_v", seed, (24.0, 14.0), "grass")
    half, yaw, width = PAVED_V_HALF_SPAN_M, PAVED_V_YAW_RAD, PAVED_V_WIDTH_M
    leg = half / math.cos(yaw)                     # end point to apex along a centre line [m]
    mitre = 0.5 * width * math.tan(yaw)            # past the apex to close the outer corner [m]
    length = PAVED_V_OVERHANG_M + leg + mitre
    mid = 0.5 * (leg + mitre - PAVED_V_OVERHANG_M)  # the box centre's distance from the end point [m]
    c, s = math.cos(yaw), math.sin(yaw)
    for sign in (-1.0, 1.0):                       # the western leg (from the start), then the eastern one
        w["terrain"]["regions"].append({"class": "concrete", "shape": "box",
                                        "center": [sign * (half - mid * c), mid * s],
                                        "size": [length, width], "yaw": -sign * yaw})
    w["start"] = {"x": -half, "y": 0.0, "yaw": yaw}
    return w


# ----------------------------------------------------------------------------------------- generated worlds
def _free_of(obstacles, x, y, r):
    for o in obstacles:
        if _obstacle_distance(o, x, y) < r:
            return False
    return True


def _obstacle_distance(o, x, y):
    """Distance from (x, y) to the obstacle's footprint (negative inside) [m]."""
    ox, oy = o["pos"][0], o["pos"][1]
    if o["shape"] == "box" or o["shape"] == "ellipsoid":
        c, s = math.cos(o["yaw"]), math.sin(o["yaw"])
        lx = c * (x - ox) + s * (y - oy)
        ly = -s * (x - ox) + c * (y - oy)
        hx, hy = o["size"][0], o["size"][1]
        dx, dy = abs(lx) - hx, abs(ly) - hy
        out = math.hypot(max(dx, 0.0), max(dy, 0.0))
        return out if out > 0 else max(dx, dy)
    return math.hypot(x - ox, y - oy) - o["size"][0]


def footprint_cells(world, o, margin_m=0.0, grid=None, axes=None):
    """The cells of the terrain grid whose centres lie within ``margin_m`` of obstacle ``o``'s footprint
    (for an axis-aligned box: within the box grown by ``margin_m``, square corners):
    ``grid[mask]`` for an array on that grid (default: a boolean mask over the whole grid). ``axes`` =
    grid_axes(world), if the caller has them."""
    xs, ys = grid_axes(world) if axes is None else axes
    if grid is None:
        grid = np.ones((ys.size, xs.size), bool)
    ox, oy = o["pos"][0], o["pos"][1]
    yaw = o.get("yaw", 0.0) if o["shape"] != "cylinder" else 0.0
    if o["shape"] == "box" and yaw == 0.0:
        # axis-aligned box: a slice of the grid (with a margin: the box grown by it, square corners)
        hx, hy = o["size"][0] + margin_m, o["size"][1] + margin_m
        j0, j1 = np.searchsorted(xs, ox - hx, "left"), np.searchsorted(xs, ox + hx, "right")
        i0, i1 = np.searchsorted(ys, oy - hy, "left"), np.searchsorted(ys, oy + hy, "right")
        return grid[i0:i1, j0:j1].ravel()
    hx = o["size"][0]
    hy = o["size"][1] if o["shape"] != "cylinder" else o["size"][0]
    reach = math.hypot(hx, hy) + margin_m
    j0, j1 = np.searchsorted(xs, [ox - reach, ox + reach])
    i0, i1 = np.searchsorted(ys, [oy - reach, oy + reach])
    X, Y = np.meshgrid(xs[j0:j1], ys[i0:i1])
    if o["shape"] == "cylinder":
        inside = np.hypot(X - ox, Y - oy) <= o["size"][0] + margin_m
    else:
        c, s = math.cos(yaw), math.sin(yaw)
        lx = np.abs(c * (X - ox) + s * (Y - oy)) - hx
        ly = np.abs(-s * (X - ox) + c * (Y - oy)) - hy
        inside = np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0)) <= margin_m
    return grid[i0:i1, j0:j1][inside]


def _urban(seed):
    rng = np.random.default_rng(seed)
    sx = sy = 40.0
    w = _base_world("urban", seed, (sx, sy), "grass")
    w["type"] = "urban"
    regions = w["terrain"]["regions"]
    half = sx / 2.0
    # Path network: 2-3 east-west and 2-3 north-south concrete paths, 2-3.5 m wide, plus one diagonal.
    xs, ys = [], []
    for axis, store in ((0, ys), (1, xs)):
        n = int(rng.integers(2, 4))
        pos = np.sort(rng.uniform(-half + 5, half - 5, n))
        for p in pos:
            width = float(rng.uniform(2.0, 3.5))
            store.append((float(p), width))
            if axis == 0:
                regions.append({"class": "concrete", "shape": "box", "center": [0.0, float(p)],
                                "size": [sx, width], "yaw": 0.0})
            else:
                regions.append({"class": "concrete", "shape": "box", "center": [float(p), 0.0],
                                "size": [width, sy], "yaw": 0.0})
    ang = float(rng.uniform(-0.8, 0.8))
    regions.append({"class": "concrete", "shape": "box", "center": [0.0, 0.0],
                    "size": [sx * 1.2, float(rng.uniform(1.8, 2.6))], "yaw": ang})
    plaza = rng.uniform(-half + 6, half - 6, 2)
    regions.append({"class": "concrete", "shape": "circle", "center": [float(plaza[0]), float(plaza[1])],
                    "radius": float(rng.uniform(2.5, 4.0))})
    # Start on the first east-west path, facing east.
    start = {"x": float(rng.uniform(-half + 4, -half + 10)), "y": ys[0][0], "yaw": 0.0}
    w["start"] = start

    def on_path(x, y, margin):
        for p, width in ys:
            if abs(y - p) < width / 2 + margin:
                return True
        for p, width in xs:
            if abs(x - p) < width / 2 + margin:
                return True
        return False

    obstacles = w["obstacles"]
    keep_clear = [(start["x"], start["y"], 3.0)]
    # every paved region (paths, the diagonal, the plaza) is painted by now
    paved = terrain_map(w) == CONCRETE
    axes = grid_axes(w)

    def place(make, tries, ok):
        for _ in range(tries):
            o = make()
            if ok(o):
                obstacles.append(o)
                return o
        return None

    def clear_of_start(o, r):
        return all(_obstacle_distance(o, cx, cy) > cr + r for cx, cy, cr in keep_clear)

    # Buildings: big boxes in the grass blocks, off the paths.
    for i in range(int(rng.integers(4, 7))):
        def make(i=i):
            hx, hy = rng.uniform(1.5, 4.0, 2)
            x, y = rng.uniform(-half + hx + 1, half - hx - 1), rng.uniform(-half + hy + 1, half - hy - 1)
            color = [float(c) for c in rng.uniform([0.55, 0.35, 0.3], [0.85, 0.6, 0.5])] + [1.0]
            return _box("building_%d" % i, "building", x, y, hx, hy, float(rng.uniform(2.5, 5.0)), 0.0, color)

        def building_ok(o):
            x, y, hx, hy = o["pos"][0], o["pos"][1], o["size"][0], o["size"][1]
            # no paved cell (any path, the diagonal, the plaza) under the footprint or within 0.3 m of it
            return (clear_of_start(o, 0.5) and not footprint_cells(w, o, 0.3, paved, axes).any()
                    and _free_of(obstacles[4:], x, y, max(hx, hy) + 1.5))
        place(make, 50, building_ok)
    # Walls: thin long boxes, some across grass, some bordering paths.
    for i in range(int(rng.integers(4, 8))):
        def make(i=i):
            length = rng.uniform(2.0, 7.0)
            yaw = float(rng.choice([0.0, math.pi / 2, rng.uniform(-math.pi, math.pi)]))
            x, y = rng.uniform(-half + 2, half - 2, 2)
            return _box("wall_%d" % i, "wall", x, y, length / 2, 0.1, float(rng.uniform(0.4, 1.2)), yaw,
                        [0.7, 0.68, 0.65, 1.0])
        place(make, 50, lambda o: (clear_of_start(o, 0.5)
                                   and _free_of(obstacles[4:], o["pos"][0], o["pos"][1], o["size"][0] + 0.8)))
    # Bushes beside paths and poles along paths' edges.
    for i in range(int(rng.integers(10, 18))):
        def make(i=i):
            r = rng.uniform(0.35, 0.8)
            x, y = rng.uniform(-half + 1, half - 1, 2)
            green = [float(rng.uniform(0.1, 0.2)), float(rng.uniform(0.3, 0.45)),
                     float(rng.uniform(0.08, 0.15)), 1.0]
            return _ell("bush_%d" % i, "bush", x, y, r, r * rng.uniform(0.8, 1.2), r * 0.8, r * 0.5, 0.0,
                        green)
        place(make, 50, lambda o: (clear_of_start(o, 0.3)
                                   and _free_of(obstacles, o["pos"][0], o["pos"][1], o["size"][0] + 0.4)))
    for i in range(int(rng.integers(8, 14))):
        def make(i=i):
            p, width = (ys + xs)[int(rng.integers(0, len(ys) + len(xs)))]
            along = rng.uniform(-half + 1, half - 1)
            side = rng.choice([-1.0, 1.0]) * (width / 2 + 0.3)
            if (ys + xs).index((p, width)) < len(ys):
                x, y = along, p + side
            else:
                x, y = p + side, along
            return _cyl("pole_%d" % i, "pole", x, y, float(rng.uniform(0.05, 0.12)), 1.5,
                        [0.3, 0.3, 0.32, 1.0])
        place(make, 50, lambda o: (clear_of_start(o, 0.3)
                                   and _free_of(obstacles, o["pos"][0], o["pos"][1], 0.6)))
    return w


#: Off-road generator parameters: counts are [low, high) ranges of rng.integers, sizes [low, high) of
#: rng.uniform [m]. ``offroad`` uses these (its worlds are unchanged by the parameters' introduction);
#: OFFROAD_DENSE_PARAMS override some of them.
OFFROAD_PARAMS = {
    "meadows": (3, 6), "meadow_radius_m": (3.0, 6.0),           # bumpy grass circles
    "thick_patches": (3, 5), "thick_radius_m": (1.5, 3.0),      # thick grass circles (the robot stalls)
    "tall_patches": (4, 7), "tall_radius_m": (1.5, 3.5),        # tall grass circles (LIDAR sees, no contact)
    "tall_spacing_m": 0.6, "tall_height_m": (0.5, 0.9),
    # tall-grass fields and thick-grass bands: boxes at random headings, sizes ((length), (width)) [m]
    "tall_fields": (0, 0), "tall_field_size_m": ((10.0, 20.0), (3.0, 6.0)),
    "thick_bands": (0, 0), "thick_band_size_m": ((6.0, 14.0), (1.5, 3.0)),
    "trees": (18, 30), "tree_radius_m": (0.12, 0.35),
    "rocks": (10, 18),
}
#: ``offroad_dense``: tasks as hard as the paper's. 60-89 trees (~3x), 6-9 thick-grass patches up to 3.5 m
#: and 1-2 thick-grass bands across the field, 2-3 tall-grass fields of 10-20 x 3-6 m at random headings (a
#: LIDAR policy must cross one or go far round) besides the small patches, tufts 0.7 m apart (0.6 in
#: offroad: fewer geoms for the camera and the broadphase), 15-24 rocks.
OFFROAD_DENSE_PARAMS = dict(OFFROAD_PARAMS, **{
    "thick_patches": (6, 10), "thick_radius_m": (1.5, 3.5),
    "tall_fields": (2, 4), "thick_bands": (1, 3), "tall_spacing_m": 0.7,
    "trees": (60, 90), "rocks": (15, 25),
})
#: ``offroad_thick``: a collection family for the stall the other worlds rarely show: 14-19 thick-grass
#: patches up to 3.5 m and 3-4 bands (14-22 % of the ground over seeds 1-6, against 5-12 % in
#: offroad_dense), 25-40 trees and 8-14 rocks so that a random walk reaches the grass between them, 1-2
#: tall-grass fields.
OFFROAD_THICK_PARAMS = dict(OFFROAD_PARAMS, **{
    "thick_patches": (14, 20), "thick_radius_m": (1.5, 3.5),
    "thick_bands": (3, 5), "tall_fields": (1, 3), "tall_spacing_m": 0.7,
    "trees": (25, 41), "rocks": (8, 15),
})

#: ``offroad_forest``: a variant no collection plan uses (generalisation): a forest of 130-179 trees (~2x
#: offroad_dense, ~6x offroad) with wider trunks, grassy clearings, few thick-grass patches, small tall-grass
#: patches and no fields or bands.
OFFROAD_FOREST_PARAMS = dict(OFFROAD_PARAMS, **{
    "meadows": (4, 8), "thick_patches": (1, 3), "tall_patches": (2, 5),
    "trees": (130, 180), "tree_radius_m": (0.15, 0.45), "rocks": (6, 12),
})

#: the off-road world types built from the offroad generator with their parameter overrides
OFFROAD_FAMILIES = {"offroad_dense": OFFROAD_DENSE_PARAMS, "offroad_thick": OFFROAD_THICK_PARAMS,
                    "offroad_forest": OFFROAD_FOREST_PARAMS}


def _offroad(seed, params=None, kind="offroad"):
    P = dict(OFFROAD_PARAMS)
    unknown = sorted(set(params or {}) - set(P))
    if unknown:
        raise WorldError("unknown off-road generator parameter(s): %s" % ", ".join(unknown))
    P.update(params or {})
    rng = np.random.default_rng(seed)
    sx = sy = 40.0
    half = sx / 2.0
    w = _base_world(kind, seed, (sx, sy), "dirt")
    w["type"] = kind
    regions = w["terrain"]["regions"]
    start = {"x": float(rng.uniform(-half + 3, -half + 8)), "y": float(rng.uniform(-5, 5)),
             "yaw": float(rng.uniform(-0.5, 0.5))}
    w["start"] = start
    keep = (start["x"], start["y"])

    def far_from_start(x, y, r):
        return math.hypot(x - keep[0], y - keep[1]) > r + 3.0

    def count(name):
        lo, hi = P[name]
        return int(rng.integers(lo, hi)) if hi > lo else 0

    def rand_patch(rmin, rmax):
        for _ in range(100):
            r = rng.uniform(rmin, rmax)
            x, y = rng.uniform(-half + r, half - r, 2)
            if far_from_start(x, y, r):
                return float(x), float(y), float(r)
        return None

    def rand_box(size_ranges):
        """A box region inside the world at a random heading, at least 3 m from the start."""
        for _ in range(100):
            length, width = (float(rng.uniform(*r)) for r in size_ranges)
            yaw = float(rng.uniform(-math.pi, math.pi))
            x, y = (float(v) for v in rng.uniform(-half + 2, half - 2, 2))
            box = {"shape": "box", "pos": [x, y, 0.0], "size": [length / 2, width / 2], "yaw": yaw}
            if _obstacle_distance(box, *keep) > 3.0:
                return {"shape": "box", "center": [x, y], "size": [length, width], "yaw": yaw}
        return None
    # Bumpy grass meadows, thick grass patches (stuck) and tall grass patches (LIDAR-visible, traversable).
    for _ in range(count("meadows")):
        p = rand_patch(*P["meadow_radius_m"])
        if p:
            regions.append({"class": "grass", "shape": "circle", "center": [p[0], p[1]], "radius": p[2]})
    for _ in range(count("thick_patches")):
        p = rand_patch(*P["thick_radius_m"])
        if p:
            regions.append({"class": "thick_grass", "shape": "circle", "center": [p[0], p[1]],
                            "radius": p[2]})
    for _ in range(count("tall_patches")):
        p = rand_patch(*P["tall_radius_m"])
        if p:
            patch = {"shape": "circle", "center": [p[0], p[1]], "radius": p[2],
                     "spacing_m": P["tall_spacing_m"],
                     "height_m": float(rng.uniform(*P["tall_height_m"]))}
            w["tall_grass"].append(patch)
            regions.append({"class": "tall_grass", "shape": "circle", "center": [p[0], p[1]], "radius": p[2]})
    for _ in range(count("thick_bands")):
        b = rand_box(P["thick_band_size_m"])
        if b:
            regions.append(dict(b, **{"class": "thick_grass"}))
    # tall fields are painted last: where one crosses thick grass, it is tall grass
    for _ in range(count("tall_fields")):
        b = rand_box(P["tall_field_size_m"])
        if b:
            w["tall_grass"].append(dict(b, spacing_m=P["tall_spacing_m"],
                                        height_m=float(rng.uniform(*P["tall_height_m"]))))
            regions.append(dict(b, **{"class": "tall_grass"}))
    obstacles = w["obstacles"]
    terrain = terrain_map(w)

    def ok(x, y, r):
        if not far_from_start(x, y, r) or not _free_of(obstacles, x, y, r + 0.8):
            return False
        cls = terrain[int((y + half) / w["resolution_m"]), int((x + half) / w["resolution_m"])] \
            if abs(x) < half and abs(y) < half else None
        return cls not in (TALL_GRASS, THICK_GRASS)
    for i in range(count("trees")):
        for _ in range(50):
            r = float(rng.uniform(*P["tree_radius_m"]))
            x, y = (float(v) for v in rng.uniform(-half + 1, half - 1, 2))
            if ok(x, y, r):
                bark = [float(rng.uniform(0.3, 0.42)), float(rng.uniform(0.22, 0.3)), 0.15, 1.0]
                obstacles.append(_cyl("tree_%d" % i, "tree", x, y, r, 2.0, bark))
                break
    for i in range(count("rocks")):
        for _ in range(50):
            rx, ry = (float(v) for v in rng.uniform(0.25, 0.8, 2))
            x, y = (float(v) for v in rng.uniform(-half + 1, half - 1, 2))
            if ok(x, y, max(rx, ry)):
                grey = float(rng.uniform(0.4, 0.6))
                rz = float(rng.uniform(0.25, 0.6))
                yaw = float(rng.uniform(-math.pi, math.pi))
                obstacles.append(_ell("rock_%d" % i, "rock", x, y, rx, ry, rz, rz * 0.4, yaw,
                                      [grey, grey * 0.95, grey * 0.9, 1.0]))
                break
    return w


def generate(kind, seed=0):
    """Build the world description of ``kind`` (urban, offroad, offroad_dense, offroad_thick, offroad_forest
    or a test world) for ``seed``."""
    if kind == "urban":
        return _urban(seed)
    if kind in ("offroad", "off-road", "off_road"):
        return _offroad(seed)
    if kind in OFFROAD_FAMILIES:
        return _offroad(seed, OFFROAD_FAMILIES[kind], kind)
    if kind in TEST_WORLDS:
        return _test_world(kind, seed)
    raise WorldError("unknown world type %r (known: %s)" % (kind, ", ".join(WORLD_TYPES)))


def save(world, path):
    with open(path, "w") as f:
        yaml.safe_dump(world, f, sort_keys=False, default_flow_style=None)


def load(path):
    with open(path) as f:
        world = yaml.safe_load(f)
    validate(world)
    return world


def is_file_spec(spec):
    """True if a launch-style world spec names a YAML file rather than a world type."""
    return spec.endswith(".yaml") or spec.endswith(".yml")


def resolve_path(path, caller_dir=""):
    """An absolute path for ``path``: a relative one is taken against ``caller_dir`` (the directory the user
    ran roslaunch from; roslaunch starts nodes in ROS_HOME, not there), or the current directory when
    ``caller_dir`` is empty. ``~`` is expanded."""
    path = os.path.expanduser(path)
    if not os.path.isabs(path):
        path = os.path.join(os.path.expanduser(caller_dir) if caller_dir else os.getcwd(), path)
    return os.path.normpath(path)


def from_spec(spec, seed=0, caller_dir=""):
    """A world from a launch-style spec: a type name (urban, offroad, wall, ...) or a path to a YAML file
    (relative paths against ``caller_dir``, see resolve_path). A missing file is a WorldError naming the
    absolute path tried."""
    if is_file_spec(spec):
        path = resolve_path(spec, caller_dir)
        if not os.path.isfile(path):
            raise WorldError("world file %r not found: tried %s%s" % (
                spec, path, "" if os.path.isabs(os.path.expanduser(spec)) else
                " (relative to %s)" % (caller_dir or "the current directory %s" % os.getcwd())))
        return load(path)
    return generate(spec, seed)


def validate(world):
    """Raise WorldError with a clear message if the description is not usable."""
    if not isinstance(world, dict):
        raise WorldError("a world description must be a mapping, got %r" % type(world).__name__)
    for key in ("name", "seed", "size_m", "resolution_m", "start", "terrain", "obstacles"):
        if key not in world:
            raise WorldError("world description lacks %r" % key)
    sx, sy = world["size_m"]
    res = world["resolution_m"]
    if not (sx > 0 and sy > 0 and 0.01 <= res <= 1.0):
        raise WorldError("bad size_m %r or resolution_m %r" % (world["size_m"], res))
    if sx / res > 4000 or sy / res > 4000:
        raise WorldError("heightfield of %.0f x %.0f cells is too large" % (sx / res, sy / res))
    terrain = world["terrain"]
    classes = [terrain["base"]] + [r["class"] for r in terrain.get("regions", [])]
    for c in classes:
        if c not in TERRAIN_IDS:
            raise WorldError("unknown terrain class %r (known: %s)" % (c, ", ".join(TERRAIN_IDS)))
    for o in world["obstacles"]:
        if o.get("shape") not in ("box", "cylinder", "ellipsoid"):
            raise WorldError("obstacle %r has unknown shape %r" % (o.get("name"), o.get("shape")))
    st = world["start"]
    if abs(st["x"]) > sx / 2 or abs(st["y"]) > sy / 2:
        raise WorldError("start pose %r is outside the world" % st)


def _region_mask(region, X, Y):
    cx, cy = region["center"]
    if region["shape"] == "circle":
        return (X - cx) ** 2 + (Y - cy) ** 2 <= region["radius"] ** 2
    if region["shape"] == "box":
        c, s = math.cos(region.get("yaw", 0.0)), math.sin(region.get("yaw", 0.0))
        lx = c * (X - cx) + s * (Y - cy)
        ly = -s * (X - cx) + c * (Y - cy)
        return (np.abs(lx) <= region["size"][0] / 2) & (np.abs(ly) <= region["size"][1] / 2)
    raise WorldError("region shape %r is not box or circle" % region["shape"])


def grid_axes(world):
    """Cell-centre coordinates (xs, ys) of the terrain map / heightfield grid [m]."""
    sx, sy = world["size_m"]
    res = world["resolution_m"]
    nx, ny = int(round(sx / res)) + 1, int(round(sy / res)) + 1
    return np.linspace(-sx / 2, sx / 2, nx), np.linspace(-sy / 2, sy / 2, ny)


def terrain_map(world):
    """uint8 array [ny, nx] of TERRAIN_* ids;
    row i is y = -sy/2 + i * res, column j is x = -sx/2 + j * res."""
    xs, ys = grid_axes(world)
    out = np.full((ys.size, xs.size), TERRAIN_IDS[world["terrain"]["base"]], np.uint8)
    for region in world["terrain"].get("regions", []):
        # evaluate the mask only on the region's bounding square (same cells, a fraction of the work)
        cx, cy = region["center"]
        reach = region["radius"] if region["shape"] == "circle" else 0.5 * math.hypot(*region["size"])
        j0, j1 = np.searchsorted(xs, [cx - reach - 1.0, cx + reach + 1.0])
        i0, i1 = np.searchsorted(ys, [cy - reach - 1.0, cy + reach + 1.0])
        X, Y = np.meshgrid(xs[j0:j1], ys[i0:i1])
        out[i0:i1, j0:j1][_region_mask(region, X, Y)] = TERRAIN_IDS[region["class"]]
    return out


def terrain_at(world, terrain, X, Y):
    """TERRAIN_* ids of terrain_map ``terrain`` at points X, Y [m] (arrays or scalars): the nearest cell,
    points outside the map clamped to its edge."""
    sx, sy = world["size_m"]
    res = world["resolution_m"]
    ny, nx = terrain.shape
    i = np.clip(np.round((np.asarray(Y) + sy / 2) / res).astype(int), 0, ny - 1)
    j = np.clip(np.round((np.asarray(X) + sx / 2) / res).astype(int), 0, nx - 1)
    return terrain[i, j]


def heightfield(world, terrain=None):
    """Heights [m] on the terrain grid: per-class noise amplitude times seeded noise, 0 on concrete."""
    if terrain is None:
        terrain = terrain_map(world)
    rng = np.random.default_rng([int(world["seed"]), 7])
    noise = rng.random(terrain.shape)
    # Light 3-tap smoothing keeps bumps a few cells wide, like tufts and ruts rather than needles.
    noise = (noise + np.roll(noise, 1, 0) + np.roll(noise, 1, 1)) / 3.0
    rough = dict(DEFAULT_ROUGHNESS_M)
    rough.update(world["terrain"].get("roughness_m", {}))
    amp = np.zeros(terrain.shape)
    for name, cid in TERRAIN_IDS.items():
        amp[terrain == cid] = float(rough.get(name, 0.0))
    h = amp * noise
    # The perimeter cells stay flat so the heightfield's edge has no ledge.
    h[0, :] = h[-1, :] = h[:, 0] = h[:, -1] = 0.0
    return h


def _jittered_grid(patch, spacing_m, jitter, rng):
    """Points of a grid of pitch spacing_m over a box or circle patch (centre, size or radius, yaw), each
    moved by up to jitter * spacing_m, in the world frame: (X, Y, keep) with keep = inside the patch.
    Draws two uniform arrays of X.size from rng (x then y jitter); callers draw more after it."""
    if patch["shape"] == "circle":
        hx = hy = patch["radius"]
    else:
        hx, hy = patch["size"][0] / 2, patch["size"][1] / 2
    gx = np.arange(-hx + spacing_m / 2, hx, spacing_m)
    gy = np.arange(-hy + spacing_m / 2, hy, spacing_m)
    GX, GY = np.meshgrid(gx, gy)
    GX = GX.ravel() + rng.uniform(-jitter, jitter, GX.size) * spacing_m
    GY = GY.ravel() + rng.uniform(-jitter, jitter, GY.size) * spacing_m
    yaw = patch.get("yaw", 0.0)
    c, s = math.cos(yaw), math.sin(yaw)
    cx, cy = patch["center"]
    X, Y = cx + c * GX - s * GY, cy + s * GX + c * GY
    if patch["shape"] == "circle":
        keep = (X - cx) ** 2 + (Y - cy) ** 2 <= patch["radius"] ** 2
    else:
        keep = np.ones(X.size, bool)
    return X, Y, keep


def tall_grass_tufts(world):
    """List of (x, y, radius, height) of tall-grass tufts, placed deterministically from the world seed."""
    tufts = []
    for i, patch in enumerate(world.get("tall_grass", [])):
        rng = np.random.default_rng([int(world["seed"]), 11, i])
        height = float(patch.get("height_m", 0.7))
        X, Y, keep = _jittered_grid(patch, float(patch.get("spacing_m", 0.4)), 0.35, rng)
        radii = rng.uniform(0.04, 0.08, X.size)
        heights = height * rng.uniform(0.7, 1.15, X.size)
        for x, y, r, h in zip(X[keep], Y[keep], radii[keep], heights[keep]):
            tufts.append((float(x), float(y), float(r), float(h)))
    return tufts


def thick_grass_clumps(world, spacing_m=0.45):
    """(x, y, half_size, height) of the low, dense clumps drawn on thick-grass regions (camera only: neither
    the LIDAR nor the contacts see them), placed deterministically from the world seed."""
    clumps = []
    for i, r in enumerate(world["terrain"].get("regions", [])):
        if r["class"] != "thick_grass":
            continue
        rng = np.random.default_rng([int(world["seed"]), 13, i])
        X, Y, keep = _jittered_grid(r, spacing_m, 0.3, rng)
        sizes = rng.uniform(0.14, 0.22, X.size)
        heights = rng.uniform(0.15, 0.28, X.size)
        for x, y, h, z in zip(X[keep], Y[keep], sizes[keep], heights[keep]):
            clumps.append((float(x), float(y), float(h), float(z)))
    return clumps


def is_free(world, x, y, clearance=ROBOT_RADIUS_M, terrain=None):
    """True if a robot at (x, y) clears every obstacle by ``clearance`` and stands on drivable ground."""
    sx, sy = world["size_m"]
    if abs(x) > sx / 2 - clearance or abs(y) > sy / 2 - clearance:
        return False
    if not _free_of(world["obstacles"], x, y, clearance):
        return False
    if terrain is not None:
        res = world["resolution_m"]
        cls = terrain[int(round((y + sy / 2) / res)), int(round((x + sx / 2) / res))]
        if cls == THICK_GRASS:
            return False
    return True
