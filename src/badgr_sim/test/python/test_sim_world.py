"""World generator: determinism per seed, YAML round trip, free start poses, test-world geometry, errors."""
import math

import numpy as np
import pytest

from badgr_sim import geo
from badgr_sim import world as W


@pytest.mark.parametrize("kind", list(W.GENERATED_WORLDS))
def test_generator_is_deterministic_per_seed(kind):
    a, b = W.generate(kind, 5), W.generate(kind, 5)
    assert a == b
    np.testing.assert_array_equal(W.heightfield(a), W.heightfield(b))
    assert W.tall_grass_tufts(a) == W.tall_grass_tufts(b)
    c = W.generate(kind, 6)
    assert c["obstacles"] != a["obstacles"]          # a new seed gives a novel world of the same type
    assert c["type"] == a["type"] == kind
    assert not np.array_equal(W.heightfield(a), W.heightfield(c))


@pytest.mark.parametrize("kind", list(W.GENERATED_WORLDS))
@pytest.mark.parametrize("seed", range(6))
def test_generated_worlds_are_40m_with_a_free_start(kind, seed):
    w = W.generate(kind, seed)
    assert w["size_m"] == [40.0, 40.0]
    terrain = W.terrain_map(w)
    st = w["start"]
    assert W.is_free(w, st["x"], st["y"], clearance=1.0, terrain=terrain)
    kinds = {o["kind"] for o in w["obstacles"]}
    if kind == "urban":
        assert {"building", "wall", "bush", "pole"} <= kinds
        assert (terrain == W.CONCRETE).any() and (terrain == W.GRASS).any()
    else:
        assert {"tree", "rock"} <= kinds
        assert (terrain == W.TALL_GRASS).any() and (terrain == W.THICK_GRASS).any()
        assert len(W.tall_grass_tufts(w)) > 50


def test_yaml_round_trip(tmp_path):
    w = W.generate("offroad", 3)
    path = str(tmp_path / "w.yaml")
    W.save(w, path)
    back = W.load(path)
    assert back == w
    np.testing.assert_array_equal(W.terrain_map(back), W.terrain_map(w))
    np.testing.assert_array_equal(W.heightfield(back), W.heightfield(w))
    assert W.from_spec(path) == w


def test_terrain_map_orientation_and_roughness():
    w = W.generate("grass_concrete", 0)
    t = W.terrain_map(w)
    res = w["resolution_m"]
    # x = -6 m is column (-6 + 12) / 0.1 = 60 (concrete), x = +6 m is column 180 (grass); y = 0 is row 50
    assert t[50, 60] == W.CONCRETE and t[50, 180] == W.GRASS
    h = W.heightfield(w, t)
    assert h[:, :110].max() == 0.0                        # concrete (x < -1 m) is flat
    grass = h[1:-1, 125:-1]
    assert 0.005 < grass.mean() < 0.02 and grass.max() <= 0.02 + 1e-9   # amplitude 0.02 m
    assert res == 0.1


def test_test_world_geometry():
    wall = [o for o in W.generate("wall")["obstacles"] if o["name"] == "wall"][0]
    assert wall["pos"][0] - wall["size"][0] == pytest.approx(3.0)    # near face 3.0 m ahead of the start
    tg = W.generate("tall_grass")
    xs = [t[0] for t in W.tall_grass_tufts(tg)]
    assert 2.9 < min(xs) and max(xs) < 4.1
    assert W.generate("grass_concrete")["start"] == {"x": -6.0, "y": 0.0, "yaw": 0.0}


def test_bad_descriptions_are_clear_errors(tmp_path):
    with pytest.raises(W.WorldError, match="unknown world type"):
        W.generate("moon")
    w = W.generate("empty")
    del w["terrain"]
    with pytest.raises(W.WorldError, match="lacks 'terrain'"):
        W.validate(w)
    w = W.generate("empty")
    w["terrain"]["base"] = "lava"
    with pytest.raises(W.WorldError, match="unknown terrain class"):
        W.validate(w)
    w = W.generate("empty")
    w["start"]["x"] = 50.0
    with pytest.raises(W.WorldError, match="outside"):
        W.validate(w)


def test_free_pose_check():
    w = W.generate("wall")
    assert W.is_free(w, 0.0, 0.0)
    assert not W.is_free(w, 3.1, 0.0)          # inside the wall
    assert not W.is_free(w, 2.8, 0.0)          # 0.2 m from its face, less than the 0.34 m robot radius
    assert not W.is_free(w, 5.9, 0.0)          # against the perimeter (x half-size 6 m)


def test_local_tangent_plane():
    ltp = geo.LocalTangentPlane(37.915021, -122.334439)
    # meridian radius at 37.915 deg: a (1 - e2) / (1 - e2 sin^2 phi)^1.5 = 6,359,800 m, so one degree of
    # latitude is 6,359,800 * pi / 180 = 111,000 m (to 0.1 %), and 100 m north is 9.0e-4 deg.
    lat, lon, alt = ltp.to_geodetic(0.0, 100.0, 0.0)
    assert lat - 37.915021 == pytest.approx(100.0 / 111000.0, rel=2e-3)
    assert lon == pytest.approx(-122.334439)
    # one degree of longitude: N cos(phi) pi / 180 = 6,386,400 * 0.7886 * pi / 180 = 87,900 m
    lat, lon, _ = ltp.to_geodetic(100.0, 0.0)
    assert lon + 122.334439 == pytest.approx(100.0 / 87900.0, rel=3e-3)
    e, n, u = ltp.to_enu(*ltp.to_geodetic(12.3, -45.6, 1.5))
    assert (e, n, u) == pytest.approx((12.3, -45.6, 1.5), abs=1e-6)
    with pytest.raises(ValueError):
        geo.LocalTangentPlane(95.0, 0.0)
    assert math.isfinite(ltp.r_meridian)


@pytest.mark.parametrize("name", ["urban_0", "offroad_0"])
def test_shipped_world_files_match_the_generator(name):
    # worlds/<type>_<seed>.yaml were written by world.save(generate(type, seed)): a change to the generator
    # that alters existing seeds shows up here (regenerate the files if it is intended)
    import os
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "worlds", name + ".yaml")
    kind, seed = name.rsplit("_", 1)
    assert W.load(path) == W.generate(kind, int(seed))
