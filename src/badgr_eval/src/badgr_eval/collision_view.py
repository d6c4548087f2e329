"""Where was the obstacle a run hit, as the camera saw it? For each collision record: the obstacle's bearing
from the camera at contact and whether any of it was inside a given horizontal field of view then, and how
far the robot drove after it last was.

    rosrun badgr_eval collisions DIR/records/*.json [--fov-deg 106,170] [--camera-x-m 0.25]

The bearing is measured from the camera (camera_x_m ahead of base_link along the heading, the sim Jackal's
0.25 m) to the obstacle's axis; "in view" means its nearest edge (the axis bearing less the angular half-width
of its largest horizontal half-extent) is within half the field of view. Headings come from the record's
ground-truth path (points every 0.1 m of travel), so distances are in metres of path, not seconds.
"""
import argparse

import numpy as np
import yaml

from badgr_eval import records as R
from badgr_eval.path_overlay import SIM_CAMERA

#: the simulated Jackal's camera, ahead of base_link [m] (its robot profile's camera block)
SIM_CAMERA_X_M = SIM_CAMERA["x_m"]


def _wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def edge_bearings_deg(path, obstacle, camera_x_m):
    """Per path point: (the unsigned bearing [deg] of the obstacle's nearest edge from the camera, 0 when the
    camera is inside its radius; the signed bearing of its axis [deg], + left). path [N, 2] (N >= 2), heading
    from consecutive points."""
    p = np.asarray(path, float)
    d = np.gradient(p, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    cam = p + camera_x_m * np.stack([np.cos(heading), np.sin(heading)], axis=1)
    ox, oy = float(obstacle["pos"][0]), float(obstacle["pos"][1])
    size = obstacle.get("size") or [0.0]
    radius = float(max(size[:2])) if obstacle.get("shape") != "cylinder" else float(size[0])
    rel = np.array([ox, oy]) - cam
    dist = np.hypot(rel[:, 0], rel[:, 1])
    signed = _wrap_deg(np.degrees(np.arctan2(rel[:, 1], rel[:, 0]) - heading))
    half = np.degrees(np.arcsin(np.clip(radius / np.maximum(dist, 1e-9), 0.0, 1.0)))
    return np.maximum(np.abs(signed) - half, 0.0), signed


def analyse(record, world, fovs_deg, camera_x_m=SIM_CAMERA_X_M, step_m=0.1):
    """One row per collision record ({} when the record is no collision or its obstacle is unknown)."""
    if record.get("outcome") != "collision" or not record.get("collisions"):
        return {}
    geom = record["collisions"][0]["geom"]
    obs = {o["name"]: o for o in world.get("obstacles", [])}.get(geom)
    path = record.get("path") or []
    if obs is None or len(path) < 4:
        return {}
    edge, signed = edge_bearings_deg(path, obs, camera_x_m)
    row = {"episode": record.get("episode"), "geom": geom, "bearing_deg": round(float(signed[-1]), 1),
           "edge_bearing_deg": round(float(edge[-1]), 1)}
    for fov in fovs_deg:
        inside = edge <= 0.5 * fov
        seen = np.flatnonzero(inside)
        row["in_view_%g" % fov] = bool(inside[-1])
        row["m_since_in_view_%g" % fov] = (round((len(path) - 1 - int(seen[-1])) * step_m, 2)
                                           if len(seen) else None)
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(prog="collisions", description=__doc__.split("\n\n")[0])
    ap.add_argument("records", nargs="+", help="episode records (DIR/records/*.json of `run`)")
    ap.add_argument("--fov-deg", type=R.number_list, default="106,170",
                    help="horizontal fields of view [deg], comma-separated (the sim's pinhole 106, "
                         "the paper's cameras 170)")
    ap.add_argument("--camera-x-m", type=float, default=SIM_CAMERA_X_M,
                    help="camera ahead of base_link [m] (default: the simulated Jackal's)")
    ap.add_argument("--json", help="also write the rows to this JSON file")
    a = ap.parse_args(argv)
    fovs = a.fov_deg

    def rows_of_record(path):
        rec = R.load(path)
        row = analyse(rec, R.load_world(rec, path, validate=False), fovs, a.camera_x_m)
        return [row] if row else []
    rows = R.rows_of("collisions", a.records, rows_of_record, (OSError, KeyError, ValueError, yaml.YAMLError))
    if rows is None:
        return 2
    print("| episode | obstacle | bearing [deg] | nearest edge [deg] | " +
          " | ".join("in %g deg / m since" % f for f in fovs) + " |")
    print("|---|---|---|---|" + "---|" * len(fovs))
    for r in rows:
        views = " | ".join("%s / %s" % ("yes" if r["in_view_%g" % f] else "no", r["m_since_in_view_%g" % f])
                           for f in fovs)
        cells = (r["episode"], r["geom"], r["bearing_deg"], r["edge_bearing_deg"], views)
        print("| %s | %s | %+.0f | %.0f | %s |" % cells)
    for f in fovs:
        n = sum(r["in_view_%g" % f] for r in rows)
        print("%d of %d collisions with the obstacle in a %g-degree view at contact" % (n, len(rows), f))
    if a.json:
        R.write_rows(a.json, rows)
    return 0
