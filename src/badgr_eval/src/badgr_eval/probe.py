"""Why did an episode fail? The model's predictions along its path, against what the robot would have done.

`probe` takes an episode record (``records/*.json`` of `run`), goes back along its ground-truth path a given
distance from where it ended (the path is sampled every 0.1 m of travel, so distance is exact where time is
not), puts the robot there at rest with the path's heading, and runs `model_checks.arc_check`: the camera
frame after a short straight warm-up, then, for each constant command, the model's collision probability and
predicted end point beside the simulator's ground truth (contact, end point) of driving it from the same
state. A model that gives every command the same collision probability, or none of them a high one before
an unavoidable contact, shows here. Beside each arc's predicted bumpiness stands the true share of its steps
the project's labeller marks bumpy; over all the frames given, a last table asks whether the bumpy prediction
follows the turn where the terrain under every arc is the same (it should not: the labels do not), and a
last line whether the collision probability ranks the arcs that hit something above those that do not.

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
            lines.append("  %-14s %-8s %-8s %-16s %-16s %-7s %s" % (
                "command", "contact", "p_coll", "true end [m]", "predicted end", "bumpy", "true bumpy"))
        true_b = r.get("bumpy_true")
        lines.append("  %-14s %-8s %-8.2f %-16s %-16s %-7.2f %s" % (
            "%.1f, %+.1f" % tuple(r["command"]), "yes" if r["contact"] else "no", r["collision_max"],
            "%.2f, %+.2f" % tuple(r["true_end"]), "%.2f, %+.2f" % tuple(r["pred_end"]), r["bumpy_mean"],
            R.fmt2(true_b)))
    return "\n".join(lines)


def turn_summary(rows):
    """Does the bumpy prediction follow the turn where the terrain does not change? Over the frames whose
    every arc stays on one terrain class without contact: per (terrain, command), the frames, the model's
    mean bumpy, the true share of bumpy steps, and the model's bumpy minus that of the frame's straightest
    command (mean, and in how many frames it is lower)."""
    from badgr_sim import world as W
    frames = {}
    for r in rows:
        frames.setdefault((r["episode"], r["back_m"]), []).append(r)
    out = {}
    for arcs in frames.values():
        kinds = {t for r in arcs for t in r["terrains"]}
        if len(kinds) != 1 or any(r["contact"] for r in arcs):
            continue
        terrain = W.TERRAIN_NAMES.get(kinds.pop(), "?")
        straight = min(arcs, key=lambda r: abs(r["command"][1]))["bumpy_mean"]
        for r in arcs:
            e = out.setdefault((terrain, tuple(r["command"])),
                               {"model": [], "true": [], "minus_straight": []})
            e["model"].append(r["bumpy_mean"])
            if r.get("bumpy_true") is not None:
                e["true"].append(r["bumpy_true"])
            e["minus_straight"].append(r["bumpy_mean"] - straight)
    return [{"terrain": t, "command": list(c), "frames": len(e["model"]),
             "model_bumpy": float(np.mean(e["model"])),
             "true_bumpy": float(np.mean(e["true"])) if e["true"] else None,
             "minus_straight": float(np.mean(e["minus_straight"])),
             "lower_than_straight": int(sum(d < -1e-9 for d in e["minus_straight"]))}
            for (t, c), e in sorted(out.items())]


def format_turn_summary(summary):
    if not summary:
        return "turns: no frame whose every arc stays on one terrain class without contact"
    head = ("terrain", "command", "frames", "model bumpy", "true bumpy", "model - straight (lower in)")
    lines = ["turns, on frames whose every arc stays on one terrain class without contact:",
             "  %-12s %-14s %-7s %-12s %-11s %s" % head]
    for e in summary:
        lines.append("  %-12s %-14s %-7d %-12.3f %-11s %+.3f (%d of %d)" % (
            e["terrain"], "%.1f, %+.1f" % tuple(e["command"]), e["frames"], e["model_bumpy"],
            "-" if e["true_bumpy"] is None else "%.3f" % e["true_bumpy"], e["minus_straight"],
            e["lower_than_straight"], e["frames"]))
    return "\n".join(lines)


def collision_summary(rows):
    """Does the model see the contacts coming? Over every probed arc: how many had a contact by ground
    truth, the model's mean collision probability on those and on the free ones, the AUC of the probability
    separating the two (0.5: blind), and within each frame (the choice the planner makes) the share of
    (contact arc, free arc) pairs the model ranks the right way round (ties count half)."""
    contact_arcs, p_contact, p_free, auc = R.separation([r["collision_max"] for r in rows],
                                                        [bool(r["contact"]) for r in rows])
    frames = {}
    for r in rows:
        frames.setdefault((r["episode"], r["back_m"]), []).append(r)
    right = []
    for arcs in frames.values():
        for a in (x for x in arcs if x["contact"]):
            for b in (x for x in arcs if not x["contact"]):
                d = a["collision_max"] - b["collision_max"]
                right.append(1.0 if d > 0 else 0.5 if d == 0 else 0.0)
    return {"arcs": int(len(rows)), "contact_arcs": contact_arcs, "p_contact": p_contact, "p_free": p_free,
            "auc": auc, "frame_pairs": len(right),
            "frame_pairs_right": float(np.mean(right)) if right else None}


def format_collision_summary(s):
    f = R.fmt2
    return ("collisions: %d of %d arcs with contact; p_coll %s on them, %s on the free ones; AUC %s; "
            "within a frame %s of %d (contact, free) pairs ranked right" % (
                s["contact_arcs"], s["arcs"], f(s["p_contact"]), f(s["p_free"]), f(s["auc"]),
                f(s["frame_pairs_right"]), s["frame_pairs"]))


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
    print(format_turn_summary(turn_summary(rows)))
    print(format_collision_summary(collision_summary(rows)))
    if a.json:
        R.write_rows(a.json, rows)
    return 0
