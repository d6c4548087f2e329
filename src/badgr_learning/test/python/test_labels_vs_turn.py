"""scripts/labels_vs_turn: the share of bumpy labels per terrain class and commanded yaw rate, by hand on a
file written here in badgr_sim's grass_concrete world (concrete for x < 0, grass for x >= 0), its GPS fixes
placed in the simulator's tangent plane."""
import json
import os

import h5py
import numpy as np
import pytest

from badgr_sim.geo import LocalTangentPlane
from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))
lvt = load_executable(os.path.join(HERE, "..", "..", "scripts", "labels_vs_turn"), "labels_vs_turn")
LAT0, LON0 = 37.915021, -122.334439   # badgr_sim SimConfig's GPS origin


def _file(path, steps, generate=True):
    """steps: [(x, y, yaw rate, bumpy, collision)]"""
    x, y, w, b, c = (np.array(v) for v in zip(*steps))
    lat, lon, _ = LocalTangentPlane(LAT0, LON0).to_geodetic(x, y)
    with h5py.File(path, "w") as f:
        if generate:
            f.attrs["generate"] = json.dumps({"run": {"world": "grass_concrete", "seed": 0}})
        f["gps"] = np.stack([lat, lon, np.zeros(len(x))], 1)
        f["commands"] = np.stack([np.full(len(x), 0.8), w], 1).astype(np.float32)
        f["bumpy"] = b.astype(bool)
        f["collision"] = c.astype(bool)


def test_shares_per_terrain_and_yaw_rate_bin(tmp_path, capsys):
    steps = [(6.0, 0.0, 0.0, k < 6, False) for k in range(8)]          # grass, straight: 6 of 8 bumpy
    steps += [(6.0, 1.0, 0.8, k < 1, False) for k in range(4)]         # grass, hard left: 1 of 4
    steps += [(6.0, 1.0, 1.0, True, False)]                             # the last bin holds its upper edge
    steps += [(-6.0, 0.0, -0.8, False, False) for _ in range(4)]       # concrete, hard right: 0 of 4
    steps += [(0.5, 0.0, 0.0, True, False), (-0.5, 0.0, 0.0, False, False)]   # within 1.5 m of the edge
    steps += [(6.0, 0.0, 0.0, False, True)]                             # a collision step
    _file(str(tmp_path / "grass_concrete_s0.h5"), steps)
    assert lvt.main([str(tmp_path)]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    rows = {(r["terrain"], r["lo"]): (r["steps"], r["bumpy"]) for r in out["rows"]}
    assert rows == {("concrete", -1.0): (4, 0.0), ("grass", -0.2): (8, 0.75),
                    ("grass", 0.6): (5, pytest.approx(2 / 5))}


def test_a_file_without_its_world_is_refused(tmp_path, capsys):
    _file(str(tmp_path / "x.h5"), [(6.0, 0.0, 0.0, True, False)], generate=False)
    assert lvt.main([str(tmp_path / "x.h5")]) == 2
    assert "not a generated file" in capsys.readouterr().err
    assert lvt.main([str(tmp_path / "empty_dir_that_is_not_there")]) == 2
    assert lvt.main([str(tmp_path), "--edges", "a,b"]) == 2


def test_windows_of_a_horizon_and_how_often_a_turn_is_held(tmp_path, capsys):
    """--horizon 3: windows of 3 steps inside one episode without a collision; counted on one terrain."""
    steps = [(6.0, 0.0, 0.9, k % 2 == 0, False) for k in range(4)]      # grass, held left: windows 0, 1
    steps += [(6.0, 0.0, 0.3, True, False) for _ in range(2)]            # windows 2, 3 mix 0.9 and 0.3
    steps += [(-6.0, 0.0, -0.9, False, False) for _ in range(3)]         # concrete, held right
    steps += [(6.0, 0.0, 0.0, True, True)]                               # a collision ends the run
    path = str(tmp_path / "grass_concrete_s0.h5")
    _file(path, steps)
    with h5py.File(path, "a") as f:    # two episodes: steps 0-5 and 6-9
        f["episode"] = np.array([0] * 6 + [1] * 4, np.int32)
    assert lvt.main([path, "--horizon", "3"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    out = json.loads(lines[-1])
    rows = {(r["terrain"], r["lo"]): (r["windows"], r["bumpy"]) for r in out["rows"]}
    # grass windows from steps 0..3: mean yaw 0.9, 0.9, 0.7, 0.5; bumpy shares 2/3, 1/3, 2/3, 2/3
    assert rows == {("grass", 0.6): (3, pytest.approx((2 / 3 + 1 / 3 + 2 / 3) / 3)),
                    ("grass", 0.2): (1, pytest.approx(2 / 3)),
                    ("concrete", -1.0): (1, 0.0)}
    # inside one episode, no collision: starts 0-3 (episode 0) and 6 (episode 1; 7 reaches the collision)
    held = out["held_turns"]
    assert (held["windows"], held["held"]) == (5, 3)
    assert held["held_share"] == pytest.approx(3 / 5) and held["mean_beyond_0.8"] == pytest.approx(3 / 5)
    assert held["mean_beyond_0.6"] == pytest.approx(4 / 5)   # and the window at 0.7
    assert "at least 0.80 rad/s one way at every step 60.00 % (3)" in lines[-2]
    assert lvt.main([path, "--horizon", "0"]) == 2
