"""Command lines of badgr_eval: run, summary, pairs, improve, compare (the nodes/ executables call these)."""
import argparse
import json
import os
import signal
import sys

import yaml

from badgr_eval import experiment as X

#: exit statuses: bad input (one line naming the key), refused (improve: not enough disk)
EXIT_BAD_INPUT = 2
EXIT_REFUSED = 3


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
        return EXIT_BAD_INPUT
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
            return EXIT_BAD_INPUT
    ref = None
    if args.reference:
        try:
            with open(args.reference) as f:
                ref = json.load(f)
            if not isinstance(ref, dict) or not isinstance(ref.get("methods"), dict):
                raise ValueError("no 'methods' table")
        except (OSError, ValueError) as e:
            print("badgr_eval summary: error: --reference %s: %s" % (args.reference, e), file=sys.stderr)
            return EXIT_BAD_INPUT
    out = args.out or args.dirs[0]
    try:
        s = summary.write(args.dirs, out, figures=not args.no_figures)
    except ValueError as e:
        print("badgr_eval summary: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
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
        return EXIT_BAD_INPUT
    if not (0 < args.min_m <= args.max_m) or args.n < 1:
        print("badgr_eval pairs: error: need 0 < --min-m <= --max-m and -n >= 1", file=sys.stderr)
        return EXIT_BAD_INPUT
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


def improve_main(argv=None):
    from badgr_eval.improve import config as C
    from badgr_eval.improve.errors import LoopError, Refused, StageError
    from badgr_eval.improve.loop import Loop
    from badgr_learning.stage_engine import StageRunner
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval improve",
                                 description="The self-improvement loop: rounds of collect -> export -> "
                                 "fine-tune -> evaluate -> keep the model if not worse. Resumable: a rerun "
                                 "skips finished stages and resumes the one that was interrupted.")
    ap.add_argument("loop", help="loop YAML (schema: the badgr_eval README_improve.md)")
    ap.add_argument("--out", required=True, help="output directory (a rerun resumes)")
    ap.add_argument("--data", default=None, help="the starting dataset (an export output directory): "
                    "replaces the YAML's data")
    ap.add_argument("--model", default=None, help="the starting model.pt: replaces the YAML's model")
    ap.add_argument("--check", action="store_true", help="validate the loop, list the stages and their "
                    "state, exit")
    args = ap.parse_args(argv)
    try:
        cfg = C.load(args.loop, overrides={"data": args.data, "model": args.model})
        C.check_experiment(cfg)
    except LoopError as e:
        print("badgr_eval improve: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.check:
        sr = StageRunner(args.out, prog="improve")
        keys = ["round_00/evaluate"] + ["round_%02d/%s" % (r, s) for r in range(1, cfg["rounds"] + 1)
                                        for s in ("collect", "export", "train", "evaluate", "decide")]
        for k in keys:
            m = sr.manifest(k)
            print("%-20s %s" % (k, m["status"] if m else "to do"))
        c = cfg["collect"]
        via = "generate (camera %s)" % c["camera"] if c["via"] == "generate" else "ros (collect_many)"
        print("%s: valid; %d rounds, %d collection chunks of %.0f s per round, collected through %s into %s"
              % (args.loop, cfg["rounds"], c["chunks"] * len(c["worlds"]), c["sim_time_s"] / c["chunks"], via,
                 os.path.join(args.out, "round_NN", "collect")), file=sys.stderr)
        return 0

    def on_term(signum, frame):
        raise KeyboardInterrupt    # the running tool gets SIGINT and closes its files (procs.run_logged)
    signal.signal(signal.SIGTERM, on_term)
    try:
        Loop(cfg, args.out, loop_path=args.loop).run()
    except Refused as e:
        print("badgr_eval improve: refused: %s" % e, file=sys.stderr)
        return EXIT_REFUSED
    except StageError as e:
        print("badgr_eval improve: error: %s" % e, file=sys.stderr)
        return 1
    except X.ExperimentError as e:      # the runner refusing the evaluation's experiment
        print("badgr_eval improve: error: evaluate.experiment: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("badgr_eval improve: interrupted; rerun the same command to resume", file=sys.stderr)
        return 130
    return 0


def rank_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval rank",
                                 description="Rank every method of one run directory against a reference "
                                 "on identical episodes (compare's paired success difference, McNemar's p, "
                                 "paired time to goal; per world type too) by a declared rule, and name the "
                                 "chosen one; rank.json and rank.md.")
    ap.add_argument("dir", help="run directory (DIR/records/*.json) holding the candidates and the reference")
    ap.add_argument("--reference", default="badgr", help="the reference method (default: badgr, the "
                    "shipped model)")
    ap.add_argument("--out", default=None, help="where to write rank.json and rank.md (default: DIR)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the bootstrap resampling")
    args = ap.parse_args(argv)
    from badgr_eval import compare as C
    if not os.path.isdir(args.dir):
        print("badgr_eval rank: error: %s is not a directory" % args.dir, file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        _, md = C.write_rank(args.dir, args.out or args.dir, args.reference, args.seed)
    except ValueError as e:
        print("badgr_eval rank: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    print(md)
    return 0


def compare_seeds_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval compare_seeds",
                                 description="Compare two training recipes, each trained with several seeds "
                                 "(one member per seed: a method of the DIRs, or DIR:METHOD), on identical "
                                 "episodes: each seed's success, each "
                                 "recipe's mean over its seeds with the seeds' spread, and the difference of "
                                 "the means with a 95 % interval from a hierarchical bootstrap over "
                                 "episodes and seeds; compare_seeds.json and compare_seeds.md.")
    ap.add_argument("dirs", nargs="*", help="run directories (DIR/records/*.json) holding the members named "
                    "by method alone")
    ap.add_argument("--a", required=True, metavar="NAME=M1,M2,...", help="recipe A (the candidate): its name "
                    "and its members, one per training seed: METHOD (of the DIRs) or DIR:METHOD")
    ap.add_argument("--b", required=True, metavar="NAME=M1,M2,...", help="recipe B (the reference)")
    ap.add_argument("--out", default=None, help="where to write compare_seeds.json and .md (default: the "
                    "first DIR; required without one)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the bootstrap resampling")
    args = ap.parse_args(argv)
    from badgr_eval import compare as C
    for d in args.dirs:
        if not os.path.isdir(d):
            print("badgr_eval compare_seeds: error: %s is not a directory" % d, file=sys.stderr)
            return EXIT_BAD_INPUT
    if not (args.out or args.dirs):
        print("badgr_eval compare_seeds: error: --out is required when no DIR is given", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        _, md = C.write_seeds(args.dirs, args.out or args.dirs[0], C.parse_recipe(args.a),
                              C.parse_recipe(args.b), args.seed)
    except ValueError as e:
        print("badgr_eval compare_seeds: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    print(md)
    return 0


def compare_main(argv=None):
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval compare",
                                 description="Compare two methods or two models on the same episodes "
                                 "(records matched by world, pair, run, noise seed): the paired difference "
                                 "A - B in success (95 % interval, McNemar's exact p) and in time to goal "
                                 "(95 % paired-bootstrap interval); compare.json and compare.md.")
    ap.add_argument("dir_a", help="run directory A (DIR/records/*.json): the candidate")
    ap.add_argument("dir_b", help="run directory B: the reference (may be DIR_A, with two methods)")
    ap.add_argument("--method-a", default=None, help="A's method (default: A's only method, else B's name)")
    ap.add_argument("--method-b", default=None, help="B's method (default: B's only method, else A's name)")
    ap.add_argument("--out", default=None, help="where to write compare.json and compare.md (default: DIR_A)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the bootstrap resampling")
    args = ap.parse_args(argv)
    from badgr_eval import compare as C
    for d in (args.dir_a, args.dir_b):
        if not os.path.isdir(d):
            print("badgr_eval compare: error: %s is not a directory" % d, file=sys.stderr)
            return EXIT_BAD_INPUT
    try:
        _, md = C.write(args.dir_a, args.dir_b, args.out or args.dir_a, args.method_a, args.method_b,
                        args.seed)
    except ValueError as e:     # CompareError, or load_records refusing two different same-named worlds
        print("badgr_eval compare: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    print(md)
    return 0
