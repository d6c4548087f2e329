"""offroad_dense: tasks as hard as the paper's off-road ones. Driving straight from the start at a goal
20-35 m away usually meets a tree, a rock or thick grass; tall-grass fields are 10-20 m long; offroad keeps
its worlds."""
import math

import numpy as np
import pytest

from badgr_sim import world as W
from badgr_sim.simulator import SimConfig, Simulator


def straight_line_blocked(kind, seeds, goals_per_seed=5):
    """Fraction of straight start -> goal lines (goals random free poses 20-35 m from the start) that pass
    within 0.3 m (the chassis' half width 0.215 m plus a margin) of a tree or rock, or over thick grass."""
    blocked = n = 0
    for seed in seeds:
        w = W.generate(kind, seed)
        t = W.terrain_map(w)
        rng = np.random.default_rng(1000 + seed)
        st = np.array([w["start"]["x"], w["start"]["y"]])
        sx, sy = w["size_m"]
        res = w["resolution_m"]
        solid = [o for o in w["obstacles"] if o["kind"] in ("tree", "rock")]
        got = 0
        while got < goals_per_seed:
            g = rng.uniform(-sx / 2 + 1, sx / 2 - 1, 2)
            if not (20 <= np.linalg.norm(g - st) <= 35 and W.is_free(w, g[0], g[1], terrain=t)):
                continue
            got += 1
            pts = st + np.outer(np.linspace(0, 1, int(np.linalg.norm(g - st) / 0.1)), g - st)
            i = np.clip(np.rint((pts[:, 1] + sy / 2) / res).astype(int), 0, t.shape[0] - 1)
            j = np.clip(np.rint((pts[:, 0] + sx / 2) / res).astype(int), 0, t.shape[1] - 1)
            thick = (t[i, j] == W.THICK_GRASS).any()
            hit = any(W._obstacle_distance(o, x, y) < 0.3 for x, y in pts[::2] for o in solid)
            blocked += bool(thick or hit)
            n += 1
    return blocked / n


def test_straight_lines_usually_meet_trees_or_thick_grass():
    # measured over seeds 0-19 (100 lines): offroad_dense 0.91, offroad 0.66
    dense = straight_line_blocked("offroad_dense", range(8))
    assert dense >= 0.8
    assert dense > straight_line_blocked("offroad", range(8))


@pytest.mark.parametrize("seed", range(6))
def test_dense_worlds_have_fields_bands_and_many_trees(seed):
    w = W.generate("offroad_dense", seed)
    assert w["type"] == "offroad_dense"
    trees = [o for o in w["obstacles"] if o["kind"] == "tree"]
    assert len(trees) >= 50                            # offroad: 18-29
    fields = [p for p in w["tall_grass"] if p["shape"] == "box"]
    assert len(fields) >= 1 and max(p["size"][0] for p in fields) >= 10.0
    t = W.terrain_map(w)
    off = W.terrain_map(W.generate("offroad", seed))
    assert (t == W.THICK_GRASS).mean() > 0.04         # 1600 m^2: > 64 m^2 of thick grass
    assert (t == W.TALL_GRASS).mean() > (off == W.TALL_GRASS).mean()


def test_generator_parameters_are_checked():
    with pytest.raises(W.WorldError, match="unknown off-road generator parameter"):
        W._offroad(0, {"treez": (1, 2)})
    # the defaults are offroad's
    assert W._offroad(3) == W.generate("offroad", 3)
    assert W._offroad(3, W.OFFROAD_PARAMS) == W.generate("offroad", 3)


def test_dense_world_simulates():
    sim = Simulator(W.generate("offroad_dense", 0), SimConfig(camera_enabled=False))
    gt = []
    for _ in range(100):
        gt += sim.step((0.5, 0.0)).ground_truth
    assert not any(g.flipped for g in gt)
    assert math.hypot(*(gt[-1].position[:2] - gt[0].position[:2])) > 0.3


def test_offroad_thick_has_several_times_the_thick_grass_of_offroad_dense():
    """offroad_thick is the collection family for the stall: 14-22 % of its ground thick grass (seeds 1-6)."""
    def thick(kind, seed):
        return float((W.terrain_map(W.generate(kind, seed)) == W.THICK_GRASS).mean())
    ours = [thick("offroad_thick", s) for s in range(1, 7)]
    for seed, fraction in zip(range(1, 7), ours):
        assert 0.12 < fraction < 0.3, (seed, fraction)
    dense = np.mean([thick("offroad_dense", s) for s in range(1, 7)])
    assert np.mean(ours) > 2 * dense, (ours, dense)


def test_offroad_forest_is_a_forest():
    """offroad_forest (generalisation only): about twice offroad_dense's trees, little thick grass, no fields;
    the start stays free (checked for every type in test_sim_world)."""
    def trees(kind, seed):
        return sum(o["kind"] == "tree" for o in W.generate(kind, seed)["obstacles"])
    forest = [trees("offroad_forest", s) for s in range(6)]
    assert all(130 <= n < 180 for n in forest), forest   # every tree of the drawn count found a place
    assert np.mean(forest) > 1.5 * np.mean([trees("offroad_dense", s) for s in range(6)])
    for s in range(6):
        t = W.terrain_map(W.generate("offroad_forest", s))
        assert (t == W.THICK_GRASS).mean() < 0.05 and (t == W.GRASS).mean() > 0.1, s
