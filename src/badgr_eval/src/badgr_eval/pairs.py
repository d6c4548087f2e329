"""Start/goal pairs that make a task: 20-35 m apart, both in free space, the goal reachable, and the
straight line between them crossing what the policy must handle (ROS-free; numpy + OpenCV).

    off-road (and test worlds): an obstacle (tree, rock) or thick grass on the straight line; tall grass
                                on it counts towards the score, but alone it does not make a pair
    urban:                      start and goal on concrete, joined by a paved (concrete-only) route, and
                                the straight line crossing grass: both a paved and a grass route exist

Deterministic per (world, seed). The obstacle footprints and the terrain map are badgr_sim.world's.
"""
import heapq
import math

import numpy as np
from badgr_sim.world import terrain_at

GRID_M = 0.2           # analysis grid [m]
CLEARANCE_M = 0.6      # start and goal keep this far from any obstacle [m]
LINE_STEP_M = 0.05


def obstacle_clearance(world, X, Y):
    """Distance [m] from each point to the nearest obstacle footprint (negative inside), as
    badgr_sim.world._obstacle_distance (ellipsoids as their bounding box)."""
    d = np.full(np.shape(X), np.inf)
    for o in world["obstacles"]:
        ox, oy = o["pos"][0], o["pos"][1]
        if o["shape"] in ("box", "ellipsoid"):
            c, s = math.cos(o["yaw"]), math.sin(o["yaw"])
            lx = c * (X - ox) + s * (Y - oy)
            ly = -s * (X - ox) + c * (Y - oy)
            dx, dy = np.abs(lx) - o["size"][0], np.abs(ly) - o["size"][1]
            out = np.hypot(np.maximum(dx, 0), np.maximum(dy, 0))
            di = np.where(out > 0, out, np.maximum(dx, dy))
        else:
            di = np.hypot(X - ox, Y - oy) - o["size"][0]
        d = np.minimum(d, di)
    return d


def line_profile(world, terrain, a, b):
    """What lies on the straight line a -> b: fraction of its length per terrain class, and the obstacles
    whose footprint comes within the robot's radius of the line (the robot would hit them)."""
    from badgr_sim import world as W
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    n = max(2, int(length / LINE_STEP_M) + 1)
    t = np.linspace(0.0, 1.0, n)
    X, Y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
    cls = terrain_at(world, terrain, X, Y)
    frac = {W.TERRAIN_NAMES[int(c)]: float(np.mean(cls == c)) for c in np.unique(cls)}
    hit = []
    for o in world["obstacles"]:
        if np.min(obstacle_clearance({"obstacles": [o]}, X, Y)) < W.ROBOT_RADIUS_M:
            hit.append(o["name"])
    return {"length_m": length, "terrain": frac, "obstacles": hit}


def _grid(world):
    sx, sy = world["size_m"]
    xs = np.arange(-sx / 2 + GRID_M / 2, sx / 2, GRID_M)
    ys = np.arange(-sy / 2 + GRID_M / 2, sy / 2, GRID_M)
    return xs, ys, np.meshgrid(xs, ys)


def _components(mask):
    import cv2
    _, labels = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    return labels


def route_length(mask, xs, ys, a, b):
    """Shortest 8-connected route [m] over the cells of mask from a to b; None if there is none."""
    ny, nx = mask.shape

    def cell(p):
        return (int(np.clip(round((p[1] - ys[0]) / GRID_M), 0, ny - 1)),
                int(np.clip(round((p[0] - xs[0]) / GRID_M), 0, nx - 1)))
    s, g = cell(a), cell(b)
    if not (mask[s] and mask[g]):
        return None
    dist = {s: 0.0}
    heap = [(0.0, s)]
    steps = [(di, dj, GRID_M * math.hypot(di, dj)) for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj]
    while heap:
        d, (i, j) = heapq.heappop(heap)
        if (i, j) == g:
            return d
        if d > dist.get((i, j), np.inf):
            continue
        for di, dj, c in steps:
            k = (i + di, j + dj)
            if 0 <= k[0] < ny and 0 <= k[1] < nx and mask[k] and d + c < dist.get(k, np.inf):
                dist[k] = d + c
                heapq.heappush(heap, (d + c, k))
    return None


def propose(world, n=5, seed=0, min_m=20.0, max_m=35.0, candidates=4000, min_separation_m=4.0,
            clear_ahead_m=4.0):
    """n pairs [{start: [x, y, yaw], goal: [x, y], ...why}] for the world, best scored first.

    The first ``clear_ahead_m`` of the straight line from the start hold no obstacle and no thick grass: a
    robot at a fixed 0.8 m/s that looks 2-3 s ahead (1.6-2.4 m; H 8 or the shipped model's 12) needs room to
    see and turn before its first obstacle
    (without it, 4 of 5 off-road starts had a rock, tree or thick grass 1-2.5 m ahead, and every method
    failed).
    """
    from badgr_sim import world as W
    terrain = W.terrain_map(world)
    xs, ys, (X, Y) = _grid(world)
    clear = obstacle_clearance(world, X, Y)
    sx, sy = world["size_m"]
    inside = (np.abs(X) < sx / 2 - 1.0) & (np.abs(Y) < sy / 2 - 1.0)
    cls = terrain_at(world, terrain, X, Y)
    drivable = inside & (clear > W.ROBOT_RADIUS_M + 0.05) & (cls != W.THICK_GRASS)
    spot = drivable & (clear > CLEARANCE_M) & (cls != W.TALL_GRASS)
    urban = world.get("type") == "urban"
    if urban:
        paved = drivable & (cls == W.CONCRETE)
        spot &= cls == W.CONCRETE
        comp = _components(paved)
    else:
        comp = _components(drivable)
    idx = np.argwhere(spot)
    if len(idx) == 0:
        return []
    rng = np.random.default_rng([int(seed), 0x9a125])
    found = []
    for _ in range(candidates):
        i, j = idx[rng.integers(len(idx))]
        a = (float(X[i, j]), float(Y[i, j]))
        d = rng.uniform(min_m, max_m)
        th = rng.uniform(-math.pi, math.pi)
        b = (a[0] + d * math.cos(th), a[1] + d * math.sin(th))
        gi = int(round((b[1] - ys[0]) / GRID_M))
        gj = int(round((b[0] - xs[0]) / GRID_M))
        if not (0 <= gi < len(ys) and 0 <= gj < len(xs)) or not spot[gi, gj] or comp[gi, gj] != comp[i, j]:
            continue
        b = (float(X[gi, gj]), float(Y[gi, gj]))
        # fast screen on the analysis grid: terrain per sample, obstacle runs where the clearance is short
        m = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / LINE_STEP_M) + 1)
        t = np.linspace(0.0, 1.0, m)
        li = np.clip(np.round((a[1] + t * (b[1] - a[1]) - ys[0]) / GRID_M).astype(int), 0, len(ys) - 1)
        lj = np.clip(np.round((a[0] + t * (b[0] - a[0]) - xs[0]) / GRID_M).astype(int), 0, len(xs) - 1)
        lc = cls[li, lj]
        blocked = clear[li, lj] < W.ROBOT_RADIUS_M
        ahead = t * math.hypot(b[0] - a[0], b[1] - a[1]) < clear_ahead_m
        if np.any(ahead & (blocked | (lc == W.THICK_GRASS))):
            continue
        obst = int(np.sum(blocked[1:] & ~blocked[:-1]) + blocked[0])
        thick, tall = float(np.mean(lc == W.THICK_GRASS)), float(np.mean(lc == W.TALL_GRASS))
        grass = float(np.mean(lc == W.GRASS))
        if urban:
            if grass < 0.25:
                continue
            score = 2.0 * grass + 0.5 * min(obst, 4)
        else:
            if obst == 0 and thick < 0.05:
                continue
            score = 1.0 * min(obst, 4) + 8.0 * thick + 4.0 * tall + 1.0 * grass
        found.append((score, a, b))
    found.sort(key=lambda f: -f[0])
    out = []
    for score, a, b in found:
        if any(math.hypot(a[0] - p["start"][0], a[1] - p["start"][1]) < min_separation_m or
               math.hypot(b[0] - p["goal"][0], b[1] - p["goal"][1]) < min_separation_m for p in out):
            continue
        mask = paved if urban else drivable
        route = route_length(mask, xs, ys, a, b)
        prof = line_profile(world, terrain, a, b)
        if route is None:
            continue
        yaw = math.atan2(b[1] - a[1], b[0] - a[0])
        out.append({"start": [round(a[0], 2), round(a[1], 2), round(yaw, 3)],
                    "goal": [round(b[0], 2), round(b[1], 2)],
                    "distance_m": round(prof["length_m"], 2), "score": round(score, 3),
                    "line_terrain": {k: round(v, 3) for k, v in sorted(prof["terrain"].items())},
                    "line_obstacles": prof["obstacles"],
                    ("paved_route_m" if urban else "free_route_m"): round(route, 1)})
        if len(out) == n:
            break
    return out


def note(p):
    terr = ", ".join("%s %.0f%%" % (k, 100 * v) for k, v in p["line_terrain"].items() if v > 0)
    obs = ", ".join(p["line_obstacles"]) or "none"
    route = ("paved route %.1f m" % p["paved_route_m"]) if "paved_route_m" in p else ("free route %.1f m"
                                                                                      % p["free_route_m"])
    return "%.1f m; line: %s; obstacles on it: %s; %s" % (p["distance_m"], terr, obs, route)
