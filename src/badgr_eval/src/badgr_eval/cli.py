"""Command lines of badgr_eval: run, summary, pairs (the nodes/ executables call these)."""
import argparse
import json
import os
import sys

import yaml

from badgr_eval import experiment as X


def run_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval run",
                                 description="Run (or resume) an experiment: every episode's record in "
                                 "DIR/records, then DIR/summary.{json,md} and DIR/fig_<world>.png.")
    ap.add_argument("experiment", help="experiment YAML (schema: the package README)")
    ap.add_argument("--out", required=True, help="output directory (a rerun skips finished episodes)")
    ap.add_argument("--jobs", type=int, default=1, help="episodes side by side (each its own master port "
                    "and ROS_HOME; on this 2-core machine keep 1)")
    ap.add_argument("--shard", default=None, help="K/N: run only the K-th of N deterministic "
                    "shares (1-based)")
    ap.add_argument("--methods", default=None, help="comma-separated method names: run only these (the "
                    "others' records are kept; the summary covers every record in DIR)")
    ap.add_argument("--keep-logs", action="store_true", help="keep every episode's ROS logs (default: only "
                    "those of episodes ending in error)")
    ap.add_argument("--bags", action="store_true", help="record each episode's camera, planner/plan and "
                    "odometry into DIR/bags/<episode>.bag (for `plan_frames`, the paper's Fig. 10)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    ap.add_argument("--no-summary", action="store_true", help="do not write the summary at the end")
    ap.add_argument("--check", action="store_true", help="validate the experiment, list its episodes, exit")
    args = ap.parse_args(argv)
    try:
        shard = X.parse_shard(args.shard) if args.shard else None
        if args.jobs < 1:
            raise X.ExperimentError("--jobs: must be >= 1, got %d" % args.jobs)
        methods = [m.strip() for m in args.methods.split(",") if m.strip()] if args.methods else None
        if args.check:
            exp = X.load(args.experiment)
            eps = X.select_methods(X.episodes(exp), exp, methods)
            if shard:
                eps = X.shard(eps, *shard)
            for e in eps:
                print(e["id"])
            print("%s: valid; %d episodes" % (args.experiment, len(eps)), file=sys.stderr)
            return 0
        from badgr_eval import runner
        records, skipped = runner.run_experiment(args.experiment, args.out, jobs=args.jobs, shard=shard,
                                                 methods=methods, progress=not args.no_progress,
                                                 keep_logs=args.keep_logs, bags=args.bags,
                                                 summarize=not args.no_summary)
    except X.ExperimentError as e:
        print("badgr_eval run: error: %s" % e, file=sys.stderr)
        return 2
    return 0


def summary_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval summary",
                                 description="Merge the records of one or more run directories into "
                                 "summary.json, summary.md and fig_<world>.png.")
    ap.add_argument("dirs", nargs="+", help="run directories (DIR/records/*.json)")
    ap.add_argument("--out", default=None, help="where to write (default: the first DIR)")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--reference", default=None, metavar="SUMMARY_JSON",
                    help="a committed summary.json: also write reproduction.md (is each method's success "
                    "inside the reference's Wilson 95 %% interval?); exit 3 if one is not")
    args = ap.parse_args(argv)
    from badgr_eval import summary
    for d in args.dirs:
        if not os.path.isdir(d):
            print("badgr_eval summary: error: %s is not a directory" % d, file=sys.stderr)
            return 2
    ref = None
    if args.reference:
        try:
            with open(args.reference) as f:
                ref = json.load(f)
            if not isinstance(ref, dict) or not isinstance(ref.get("methods"), dict):
                raise ValueError("no 'methods' table")
        except (OSError, ValueError) as e:
            print("badgr_eval summary: error: --reference %s: %s" % (args.reference, e), file=sys.stderr)
            return 2
    out = args.out or args.dirs[0]
    try:
        s = summary.write(args.dirs, out, figures=not args.no_figures)
    except ValueError as e:
        print("badgr_eval summary: error: %s" % e, file=sys.stderr)
        return 2
    if not s["episodes"]:
        print("badgr_eval summary: error: no records in %s" % " ".join(args.dirs), file=sys.stderr)
        return 1
    if ref is not None:
        rows, ok = summary.reproduce(s, ref)
        md = summary.reproduce_markdown(rows, ok, os.path.basename(os.path.dirname(
            os.path.abspath(args.reference))) + "/" + os.path.basename(args.reference))
        with open(os.path.join(out, "reproduction.md"), "w") as f:
            f.write(md)
        print(md)
        return 0 if ok else 3
    return 0


def pairs_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval pairs",
                                 description="Propose start/goal pairs for a world (YAML for an experiment's "
                                 "worlds list on stdout).")
    ap.add_argument("--world", required=True, help="world type (urban, offroad, ...) or a world YAML")
    ap.add_argument("--seed", type=int, default=0, help="world seed (a type); also seeds the search")
    ap.add_argument("-n", type=int, default=5, help="number of pairs")
    ap.add_argument("--min-m", type=float, default=20.0, help="shortest start-goal distance [m]")
    ap.add_argument("--max-m", type=float, default=35.0, help="longest start-goal distance [m]")
    ap.add_argument("--clear-ahead-m", type=float, default=4.0, help="the straight line's first metres from "
                    "the start hold no obstacle and no thick grass [m]")
    args = ap.parse_args(argv)
    from badgr_sim import world as W
    from badgr_eval import pairs as P
    try:
        world = W.from_spec(args.world, args.seed)
    except (W.WorldError, OSError) as e:
        print("badgr_eval pairs: error: --world: %s" % e, file=sys.stderr)
        return 2
    if not (0 < args.min_m <= args.max_m) or args.n < 1:
        print("badgr_eval pairs: error: need 0 < --min-m <= --max-m and -n >= 1", file=sys.stderr)
        return 2
    found = P.propose(world, n=args.n, seed=args.seed, min_m=args.min_m, max_m=args.max_m,
                      clear_ahead_m=args.clear_ahead_m)
    if args.world.endswith((".yaml", ".yml")):
        lines = ["- world: %s" % yaml.safe_dump(args.world).splitlines()[0]]
    else:
        lines = ["- type: %s" % args.world, "  seed: %d" % args.seed]
    lines.append("  pairs:")
    for p in found:
        vals = tuple(p["start"]) + tuple(p["goal"]) + (P.note(p),)
        lines.append("    - {start: [%g, %g, %g], goal: [%g, %g]}  # %s" % vals)
    print("\n".join(lines))
    if len(found) < args.n:
        print("badgr_eval pairs: found only %d of %d pairs" % (len(found), args.n), file=sys.stderr)
        return 1
    return 0
