"""Does the model know how close it may pass an obstacle? A tree trunk beside an arc, at offsets either
side, in the empty test world: the simulator's contact against the model's collision probability
(`model_checks.pass_check`).

Most of BADGR's off-road collisions are not head-on but at the robot's side, passing an obstacle it had
seen (doc/experiments.md, "What BADGR hits off-road"). A model that knows the clearance gives the offsets
that touch a high probability and the free ones a low one, on the outside of a turn as on its inside.

    rosrun badgr_eval clearance [--model M] [--yaw-rates 0,-0.5,0.5] [--offsets-m 0.3,0.4,0.5,0.6,0.8]
                                [--step K] [--json OUT]

Prints one row per yaw rate, side and offset, then per yaw rate and turn side the model's mean collision
probability on the offsets that touched and on those that did not, then the same over all arcs with the
AUC between them; the last line is one JSON object.
"""
import argparse
import json
import sys

import numpy as np

from badgr_eval import experiment as X
from badgr_eval import model_checks
from badgr_eval import records as R


def summary(rows):
    """Per (yaw rate, turn side): offsets that touched and not, and the model's mean probability on each."""
    out = []
    for key in sorted({(r["yaw_rate"], r["turn_side"], r["side"]) for r in rows}):
        sub = [r for r in rows if (r["yaw_rate"], r["turn_side"], r["side"]) == key]
        hit = [r["collision_max"] for r in sub if r["contact"]]
        free = [r["collision_max"] for r in sub if not r["contact"]]
        out.append({"yaw_rate": key[0], "turn_side": key[1], "side": key[2],
                    "touching": len(hit), "free": len(free),
                    "p_touching": float(np.mean(hit)) if hit else None,
                    "p_free": float(np.mean(free)) if free else None,
                    "widest_touching_m": max((r["offset_m"] for r in sub if r["contact"]), default=None)})
    return out


def overall(rows):
    """Over every arc: how many touched, the model's mean probability on those and on the free ones, and the
    AUC between the two (1: every touching offset above every free one)."""
    touching, p_touching, p_free, auc = R.separation([r["collision_max"] for r in rows],
                                                     [r["contact"] for r in rows])
    return {"arcs": int(len(rows)), "touching": touching, "p_touching": p_touching, "p_free": p_free,
            "auc": auc}


def format_rows(rows, summ):
    f = R.fmt2
    lines = ["| yaw rate [rad/s] | side | of the turn | offset [m] | contact | p_coll |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %+.2f | %s | %s | %.2f | %s | %.2f |" % (
            r["yaw_rate"], r["side"], r["turn_side"], r["offset_m"], "yes" if r["contact"] else "no",
            r["collision_max"]))
    lines += ["", "| yaw rate [rad/s] | side | of the turn | touching offsets (widest [m]) | p_coll touching "
              "| p_coll free |", "|---|---|---|---|---|---|"]
    for s in summ:
        lines.append("| %+.2f | %s | %s | %d (%s) | %s | %s |" % (
            s["yaw_rate"], s["side"], s["turn_side"], s["touching"], f(s["widest_touching_m"]),
            f(s["p_touching"]), f(s["p_free"])))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="clearance", description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="TorchScript model (default: the shipped one)")
    ap.add_argument("--yaw-rates", type=R.number_list, default="0,-0.5,0.5", help="rad/s, comma-separated")
    ap.add_argument("--offsets-m", type=R.number_list, default="0.3,0.4,0.5,0.6,0.8",
                    help="trunk centre off the arc [m], comma-separated")
    ap.add_argument("--step", type=int, default=None, help="the arc's step the trunk stands beside "
                    "(default: the horizon's middle)")
    ap.add_argument("--json", help="also write the rows to this JSON file")
    a = ap.parse_args(argv)
    path = a.model or X.default_model()
    try:
        import torch
        from badgr_learning.planning_module import load_ops
        load_ops()
        net = torch.jit.load(path, map_location="cpu")
        meta = model_checks.model_meta(path)
        speed = float(X.planner_defaults()["fixed_linear_mps"])
        rows = model_checks.pass_check(net, meta, a.yaw_rates, a.offsets_m, a.step, speed_mps=speed)
    except (OSError, ValueError, RuntimeError) as e:
        print("clearance: %s" % e, file=sys.stderr)
        return 2
    summ, total = summary(rows), overall(rows)
    print(format_rows(rows, summ))
    f = R.fmt2
    print("\nall arcs: %d of %d touch; p_coll %s on them, %s on the free ones; AUC %s" % (
        total["touching"], total["arcs"], f(total["p_touching"]), f(total["p_free"]), f(total["auc"])))
    if a.json:
        R.write_rows(a.json, rows)
    print(json.dumps({"model": path, "overall": total, "summary": summ}))
    return 0
