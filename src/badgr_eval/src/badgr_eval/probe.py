"""Why did an episode fail? The model's predictions along its path, against what the robot would have done.

`probe` takes an episode record (``records/*.json`` of `run`), goes back along its ground-truth path a given
distance from where it ended (the path is sampled every 0.1 m of travel, so distance is exact where time is
not), puts the robot there at rest with the path's heading, and runs `model_checks.arc_check`: the camera
frame after a short straight warm-up, then, for each constant command, the model's collision probability and
predicted end point beside the simulator's ground truth (contact, end point) of driving it from the same
state. A model that gives every command the same collision probability, or none of them a high one before
an unavoidable contact, shows here.

    rosrun badgr_eval probe DIR/records/urban_101__p03__badgr__r00.json [--model M] [--back-m 1.6,2.4,3.2]
"""
import argparse
import math

import numpy as np

from badgr_eval import experiment as X
from badgr_eval import model_checks
from badgr_eval import records as R

#: constant commands probed: the planner's fixed speed and this many yaw rates evenly over its limits
N_COMMANDS = 5


def pose_back(path, back_m, tangent_m=0.3):
    """(x, y, yaw) at ``back_m`` of travel before the end of ``path`` [[x, y], ...]; yaw along the path
    over the next ``tangent_m`` (the heading the robot had there)."""
    p = np.asarray(path, dtype=float)
    if len(p) < 2:
        raise ValueError("the path has %d points: nothing to go back along" % len(p))
    seg = np.hypot(*np.diff(p, axis=0).T)
    from_end = np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])  # travel left to the end at each point
    k = int(np.argmin(np.abs(from_end - back_m)))
    k = min(k, len(p) - 2)
    j = k + 1
    while j < len(p) - 1 and from_end[k] - from_end[j] < tangent_m:
        j += 1
    d = p[j] - p[k]
    return float(p[k][0]), float(p[k][1]), math.atan2(d[1], d[0]), float(from_end[k])


def resolve_model(record, model=None):
    if model:
        return model
    m = record.get("model") or "default"
    return X.default_model() if m == "default" else m


def probe(record_path, model=None, back_m=(1.6, 2.4, 3.2), commands=None, warm_s=0.5):
    """Rows per (back_m, command): the model's collision max and end point beside the ground truth.
    ``commands`` [(v, w), ...] default to N_COMMANDS over the planner's limits at its fixed speed, which is
    also the speed of the straight warm-up."""
    import torch
    rec = R.load(record_path)
    path = resolve_model(rec, model)
    from badgr_learning.planning_module import load_ops
    load_ops()  # model.pt calls badgr::action_lstm (libbadgr_planner_ops): a clear error if it is not built
    net = torch.jit.load(path, map_location="cpu")
    meta = model_checks.model_meta(path)
    world = R.load_world(rec, record_path)
    planner = X.planner_defaults()
    commands = list(commands or model_checks.constant_commands(N_COMMANDS, planner))
    warm_cmd = (float(planner["fixed_linear_mps"]), 0.0)
    out = []
    for b in back_m:
        x, y, yaw, actual = pose_back(rec["path"], b)
        # arc_check warms up for warm_s straight ahead, so start that much further back
        x0, y0 = x - warm_cmd[0] * warm_s * math.cos(yaw), y - warm_cmd[0] * warm_s * math.sin(yaw)
        rows = model_checks.arc_check(net, world, (x0, y0, yaw), commands, meta, warm_s=warm_s,
                                      warm_cmd=warm_cmd)
        for r in rows:
            r.update({"episode": rec["episode"], "outcome": rec["outcome"], "reason": rec.get("reason"),
                      "back_m": round(actual, 2), "pose": [round(x, 2), round(y, 2), round(yaw, 3)]})
            out.append(r)
    return out


def format_rows(rows):
    lines = []
    key = None
    for r in rows:
        if (r["episode"], r["back_m"]) != key:
            key = (r["episode"], r["back_m"])
            lines.append("%s (%s: %s), %.1f m before the end, pose %s" % (
                r["episode"], r["outcome"], r["reason"], r["back_m"], r["pose"]))
            lines.append("  %-14s %-8s %-8s %-16s %-16s %s" % (
                "command", "contact", "p_coll", "true end [m]", "predicted end", "bumpy"))
        lines.append("  %-14s %-8s %-8.2f %-16s %-16s %.2f" % (
            "%.1f, %+.1f" % tuple(r["command"]), "yes" if r["contact"] else "no", r["collision_max"],
            "%.2f, %+.2f" % tuple(r["true_end"]), "%.2f, %+.2f" % tuple(r["pred_end"]), r["bumpy_mean"]))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="probe", description=__doc__.split("\n\n")[0])
    ap.add_argument("records", nargs="+", help="episode records (DIR/records/*.json of `run`)")
    ap.add_argument("--model", help="TorchScript model (default: the record's model)")
    ap.add_argument("--back-m", type=R.number_list, default="1.6,2.4,3.2",
                    help="distances back along the path from its end [m], comma-separated")
    ap.add_argument("--json", help="also write the rows to this JSON file")
    a = ap.parse_args(argv)
    rows = R.rows_of("probe", a.records, lambda path: probe(path, a.model, a.back_m))
    if rows is None:
        return 2
    print(format_rows(rows))
    if a.json:
        R.write_rows(a.json, rows)
    return 0
