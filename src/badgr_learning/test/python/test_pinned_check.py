"""scripts/pinned_check: windows where odometry drove on while GPS stood still, by hand on a file written
here (4 Hz, one episode; 0.9 m/s along x the whole time, GPS following it except for a 20 s stretch). GPS
moves 0.225 m a step, so the 1.5-m bound falls between 6 steps (1.35 m) and 7 (1.575 m), never on one."""
import json
import os

import h5py
import numpy as np

from badgr_sim.geo import LocalTangentPlane
from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))
pc = load_executable(os.path.join(HERE, "..", "..", "scripts", "pinned_check"), "pinned_check")
LAT0, LON0 = 37.915021, -122.334439


def _file(path, n=240, pinned=(80, 160), collision_at=None, episodes=None):
    t = np.arange(n) * 0.25
    x = t * 0.9                                      # odometry: 0.9 m/s along x throughout
    gx = x.copy()
    a, b = pinned
    gx[a:b] = gx[a]                                  # GPS stands still for (b - a) steps
    gx[b:] = gx[b:] - (gx[b] - gx[a])
    lat, lon, _ = LocalTangentPlane(LAT0, LON0).to_geodetic(gx, np.zeros(n))
    gps = np.stack([np.broadcast_to(lat, (n,)), lon, np.zeros(n)], 1)
    coll = np.zeros(n, np.float32)
    if collision_at is not None:
        coll[collision_at] = 1
    with h5py.File(path, "w") as f:
        f.attrs["dt"] = 0.25
        f["stamp"] = t
        f["episode"] = np.zeros(n, np.int64) if episodes is None else episodes
        f["position"] = np.stack([x, np.zeros(n)], 1)
        f["gps"] = gps
        f["collision"] = coll


def test_a_stretch_with_gps_still_and_odometry_driving_is_counted_once(tmp_path, capsys):
    _file(str(tmp_path / "offroad_dense_s1.h5"))                       # 20 s pinned: steps 80-159
    _file(str(tmp_path / "offroad_dense_s2.h5"), pinned=(0, 0))         # never pinned
    assert pc.main([str(tmp_path), "--window-s", "10", "--odom-m", "5", "--gps-m", "1.5"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    js = json.loads(out[-1])
    # a window of 10 s (steps i..i+40) is pinned when GPS moved <= 1.5 m (6 of its 0.225-m steps) while
    # odometry moved 9 m; GPS stands still from step 80 to 160, so windows start at 74..126 and cover
    # steps 74..166
    mask = pc.pinned_mask(*[np.asarray(h5py.File(str(tmp_path / "offroad_dense_s1.h5"), "r")[k])
                            for k in ("stamp", "episode", "position", "gps")])
    idx = np.nonzero(mask)[0]
    assert idx[0] == 74 and idx[-1] == 166 and len(idx) == 93
    assert js["pinned"] == len(idx) and js["steps"] == 480
    assert js["by_type"]["offroad_dense"]["files_pinned"] == 1
    assert "- offroad_dense_s1.h5: 93 of 240 steps pinned" in out


def test_windows_do_not_span_episodes_and_collision_labels_are_counted(tmp_path, capsys):
    ep = np.zeros(240, np.int64)
    ep[100:] = 1                                      # a reset 20 steps into the stretch
    _file(str(tmp_path / "offroad_s3.h5"), collision_at=110, episodes=ep)
    assert pc.main([str(tmp_path)]) == 0
    js = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    # episode 0's windows end by step 99, so start by 59: GPS moved 21 steps, not pinned; episode 1's
    # start at 100..126 and cover steps 100..166
    assert js["pinned"] == 67 and js["pinned_collisions"] == 1


def test_an_empty_folder_is_refused(tmp_path, capsys):
    assert pc.main([str(tmp_path)]) == 2
    assert "no dataset files" in capsys.readouterr().err
