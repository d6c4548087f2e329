"""The urban generator keeps buildings off paved ground (paths, the diagonal, the plaza): no terrain cell
under a building footprint is concrete, for seeds 0-300 and 1207 (where a building once stood 69 % on a
path)."""
import numpy as np

from badgr_sim import world as W


def paved_fraction(world, o, paved):
    cells = W.footprint_cells(world, o, 0.0, paved)
    return float(cells.mean()) if cells.size else 0.0


def test_footprint_cells_of_a_box_by_hand():
    w = W.generate("empty", 0)                         # 20 x 20 m at 0.1 m: cell centres at multiples of 0.1
    box = {"shape": "box", "pos": [1.03, 2.03, 0.5], "size": [0.5, 0.25, 0.5], "yaw": 0.0}
    # x in [0.53, 1.53] -> centres 0.6 .. 1.5 = 10; y in [1.78, 2.28] -> 1.8 .. 2.2 = 5
    assert W.footprint_cells(w, box).size == 50
    # grown by 0.1 m: x 0.5 .. 1.6 = 12, y 1.7 .. 2.3 = 7
    assert W.footprint_cells(w, box, 0.1).size == 84
    rotated = dict(box, yaw=0.3)
    assert 45 <= W.footprint_cells(w, rotated).size <= 65   # area 0.5 m^2 = ~50 cells


def test_no_building_on_a_paved_path():
    bad = []
    n = 0
    for seed in list(range(301)) + [1207]:
        w = W.generate("urban", seed)
        paved = W.terrain_map(w) == W.CONCRETE
        for o in w["obstacles"]:
            if o["kind"] == "building":
                n += 1
                f = paved_fraction(w, o, paved)
                if f > 0:
                    bad.append((seed, o["name"], round(f, 3)))
    assert n > 1000                                    # 4-6 tried per world; most fit
    assert not bad


def test_urban_worlds_keep_their_paths_and_buildings():
    w = W.generate("urban", 1207)
    assert sum(o["kind"] == "building" for o in w["obstacles"]) >= 3
    assert np.mean(W.terrain_map(w) == W.CONCRETE) > 0.15
