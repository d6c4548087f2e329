"""The paved_v test world against its layout worked out by hand (doc/experiments.md, "The rostest world"):
a 24 x 14 m grass world, a paved V of two 2.5 m wide concrete legs at +-30 deg from the start (-8, 0) to the
goal (8, 0) by way of the apex (0, 8 tan 30 deg), no obstacles but the perimeter.

Hand arithmetic used below (tan 30 = 1 / sqrt(3), sin 30 = 1 / 2, cos 30 = sqrt(3) / 2):
  apex            (0, 8 / sqrt(3)) = (0, 4.6188)
  leg             8 / cos 30 = 16 / sqrt(3) = 9.2376 m from each end point to the apex
  paved route     2 x 9.2376 = 18.475 m along the centre lines, 18.475 / 16 = 2 / sqrt(3) = 1.1547
  a leg's edges   1.25 m either side of its centre line: at a fixed x, 1.25 / cos 30 = 1.4434 m above or below
  outer corner    (0, 4.6188 + 1.4434) = (0, 6.0622); inner corner (0, 4.6188 - 1.4434) = (0, 3.1754)
  shortest paved  a point robot cutting the inner corner: 2 x sqrt(8^2 + 3.1754^2) = 17.214 m (1.076 x 16)
  straight line   y = 0 is within 1.25 m of the western centre line while (x + 8) sin 30 <= 1.25, i.e.
                  x <= -5.5: concrete for 2.5 m at each end, grass for |x| < 5.5 (11 of its 16 m)
"""
import math

import numpy as np
import pytest

from badgr_sim import world as W

SQRT3 = math.sqrt(3.0)
START, GOAL, APEX = (-8.0, 0.0), (8.0, 0.0), (0.0, 8.0 / SQRT3)


@pytest.fixture(scope="module")
def world():
    return W.generate("paved_v", 0)


@pytest.fixture(scope="module")
def terrain(world):
    return W.terrain_map(world)


def cls(world, terrain, x, y):
    """The terrain class of the grid cell nearest to (x, y): row (y + 7) / 0.1, column (x + 12) / 0.1."""
    return int(terrain[int(round((y + 7.0) / 0.1)), int(round((x + 12.0) / 0.1))])


def along(p, q, f):
    return p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])


def test_size_start_and_listing(world, terrain):
    assert "paved_v" in W.TEST_WORLDS and "paved_v" in W.WORLD_TYPES
    assert world["size_m"] == [24.0, 14.0] and world["resolution_m"] == 0.1
    assert terrain.shape == (141, 241)                   # 14 / 0.1 + 1 rows, 24 / 0.1 + 1 columns
    assert world["terrain"]["base"] == "grass"
    st = world["start"]
    assert (st["x"], st["y"]) == START and st["yaw"] == pytest.approx(math.radians(30.0))
    assert W.is_free(world, *START, terrain=terrain) and W.is_free(world, *GOAL, terrain=terrain)
    assert cls(world, terrain, *START) == W.CONCRETE and cls(world, terrain, *GOAL) == W.CONCRETE
    W.validate(world)


def test_legs_are_concrete_with_grass_beside_them(world, terrain):
    for end in (START, GOAL):
        # the centre line every 0.1 m from the end point to the apex
        for f in np.linspace(0.0, 1.0, 93):
            assert cls(world, terrain, *along(end, APEX, f)) == W.CONCRETE, (end, f)
        # at mid-leg, 1.1 m either side of the centre line is concrete, 1.5 m is grass
        # (the western leg's normal is (-sin 30, cos 30) = (-0.5, 0.866), the eastern one's (0.5, 0.866))
        mx, my = along(end, APEX, 0.5)
        nx, ny = (-0.5 if end == START else 0.5), SQRT3 / 2
        for d, want in ((1.1, W.CONCRETE), (-1.1, W.CONCRETE), (1.5, W.GRASS), (-1.5, W.GRASS)):
            assert cls(world, terrain, mx + d * nx, my + d * ny) == want, (end, d)
        # a leg reaches 1.5 m behind its end point: 1.4 m behind (x -+ 1.4 cos 30, y - 0.7) is concrete
        bx = end[0] + (-1.0 if end == START else 1.0) * 1.4 * SQRT3 / 2
        assert cls(world, terrain, bx, -0.7) == W.CONCRETE


def test_apex_is_mitred(world, terrain):
    assert cls(world, terrain, *APEX) == W.CONCRETE
    assert cls(world, terrain, 0.0, 5.9) == W.CONCRETE        # below the outer corner (0, 6.062)
    assert cls(world, terrain, 0.0, 6.3) == W.GRASS           # beyond it
    assert cls(world, terrain, 0.0, 3.3) == W.CONCRETE        # above the inner corner (0, 3.175)
    assert cls(world, terrain, 0.0, 3.0) == W.GRASS           # below it
    assert not (terrain[int(round(6.4 / 0.1)) + 70:, :] == W.CONCRETE).any()   # no concrete above y = 6.4


def test_straight_line_crosses_grass(world, terrain):
    assert cls(world, terrain, 0.0, 0.0) == W.GRASS           # the straight line's midpoint
    xs = np.round(np.arange(-8.0, 8.0 + 1e-9, 0.1), 1)
    line = np.array([cls(world, terrain, x, 0.0) for x in xs])
    paved = np.abs(xs) >= 5.6                                 # within 1.25 m of a centre line: |x| >= 5.5
    grass = np.abs(xs) <= 5.4
    assert (line[paved] == W.CONCRETE).all() and (line[grass] == W.GRASS).all()
    assert np.mean(line == W.GRASS) == pytest.approx(11.0 / 16.0, abs=0.02)


def test_paved_route_length(world, terrain):
    # the apex where the two regions' centre lines cross, from their centres and yaws
    (a, b) = world["terrain"]["regions"]
    (ax, ay), (bx, by) = a["center"], b["center"]
    ta, tb = math.tan(a["yaw"]), math.tan(b["yaw"])
    x = (by - ay + ta * ax - tb * bx) / (ta - tb)
    assert (x, ay + ta * (x - ax)) == pytest.approx(APEX)
    assert (math.degrees(a["yaw"]), math.degrees(b["yaw"])) == pytest.approx((30.0, -30.0))
    assert a["size"][1] == b["size"][1] == 2.5
    route = math.dist(START, APEX) + math.dist(APEX, GOAL)
    assert route == pytest.approx(18.475, abs=1e-3) and route / 16.0 == pytest.approx(2.0 / SQRT3)
    assert route / 16.0 <= 1.2                                 # issue #28: at most 20 % longer
    # a point robot can cut the inner corner: the shortest route on concrete is 17.214 m (1.076 x 16).
    # The shortest path over the grid's concrete cells connects start and goal and is no shorter than that
    # (less 0.1 m: a step between two concrete cells may clip the inner corner); its 16 step directions
    # make a straight line up to 2.75 % longer ((1 + 0.236 t) / sqrt(1 + t^2) at t = 0.236), hence <= 17.69
    d = shortest_on(terrain, W.CONCRETE, START, GOAL)
    assert 17.1 < d < 17.214 * 1.0275 + 0.01


def shortest_on(terrain, cid, p, q, res=0.1):
    """Dijkstra over the cells of class ``cid`` from p to q [m], steps to the 16 neighbours of a cell (the 8
    adjacent ones and the 8 a knight's move away): the path length in metres (inf if q is not reached)."""
    import heapq
    ok = terrain == cid
    ny, nx = ok.shape
    src = (int(round((p[1] + 7.0) / res)), int(round((p[0] + 12.0) / res)))
    dst = (int(round((q[1] + 7.0) / res)), int(round((q[0] + 12.0) / res)))
    dist = np.full(ok.shape, np.inf)
    dist[src] = 0.0
    heap = [(0.0, src)]
    steps = [(di, dj, res * math.hypot(di, dj)) for di in range(-2, 3) for dj in range(-2, 3)
             if max(abs(di), abs(dj)) == 1 or sorted((abs(di), abs(dj))) == [1, 2]]
    while heap:
        d, (i, j) = heapq.heappop(heap)
        if (i, j) == dst:
            return d
        if d > dist[i, j]:
            continue
        for di, dj, c in steps:
            a, b = i + di, j + dj
            if 0 <= a < ny and 0 <= b < nx and ok[a, b] and d + c < dist[a, b]:
                dist[a, b] = d + c
                heapq.heappush(heap, (d + c, (a, b)))
    return math.inf


def test_perimeter_and_nothing_else(world):
    obstacles = world["obstacles"]
    assert sorted(o["name"] for o in obstacles) == ["perimeter_%s" % d for d in "ensw"]
    faces = {}
    for o in obstacles:
        (x, y, _), (hx, hy, _) = o["pos"], o["size"]
        faces[o["name"]] = (x - hx, x + hx, y - hy, y + hy)
    assert faces["perimeter_e"][0] == pytest.approx(12.0) and faces["perimeter_w"][1] == pytest.approx(-12.0)
    assert faces["perimeter_n"][2] == pytest.approx(7.0) and faces["perimeter_s"][3] == pytest.approx(-7.0)
    assert world["tall_grass"] == [] and W.thick_grass_clumps(world) == []
    # the apex's outer corner (y 6.06) keeps 0.9 m from the north wall: a robot on the concrete is free there
    assert W.is_free(world, 0.0, 6.0) and not W.is_free(world, 0.0, 6.8)


def test_grass_is_bumpy_and_concrete_flat(world, terrain):
    h = W.heightfield(world, terrain)
    inner = np.zeros_like(terrain, bool)
    inner[1:-1, 1:-1] = True
    assert h[terrain == W.CONCRETE].max() == 0.0
    grass = h[inner & (terrain == W.GRASS)]
    assert 0.005 < grass.mean() < 0.02 and grass.max() <= 0.02 + 1e-9


def test_yaml_round_trip(world, tmp_path):
    path = str(tmp_path / "paved_v.yaml")
    W.save(world, path)
    assert W.load(path) == world
    assert W.from_spec("paved_v") == world
