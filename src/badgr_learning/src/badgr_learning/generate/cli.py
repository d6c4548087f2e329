"""`rosrun badgr_learning generate PLAN.yaml --out DATASET_DIR [--jobs J] [--shard K/N] [--verify [--manifest
FILE]] [--merge]`: the
command line of the generator (badgr_learning.generate.runner does the work). Exit status 0 when every
world is generated (or skipped, finished before) or verified; 1 when a world failed or verification found
a difference; 2 on a bad plan or argument."""
import argparse
import os
import sys

from badgr_learning.generate.plan import PlanError, load_plan, parse_shard


def main(argv=None):
    ap = argparse.ArgumentParser(prog='generate', description='Generate a labelled BADGR dataset from a '
                                 'plan with the simulator in-process (no ROS).')
    ap.add_argument('plan', metavar='PLAN.yaml',
                    help='world types x seeds x duration (config/generate_*.yaml)')
    ap.add_argument('--out', metavar='DATASET_DIR', required=True, help='dataset folder (created; resumed)')
    ap.add_argument('--jobs', type=int, default=1, help='worlds in parallel processes, one thread each '
                    '(default 1)')
    ap.add_argument('--shard', metavar='K/N', help='only every N-th world from the K-th (0-based): one of N '
                    'machines')
    ap.add_argument('--verify', action='store_true', help='regenerate every world of the plan (shard) and '
                    'compare with the manifest and the files; writes nothing into DATASET_DIR')
    ap.add_argument('--manifest', metavar='FILE',
                    help='with --verify: compare the regenerated files with this manifest (e.g. one '
                    'committed beside the plan) instead of DATASET_DIR\'s files')
    ap.add_argument('--merge', action='store_true', help='join the shard manifests in DATASET_DIR (the '
                    'shards of this plan, run with --shard K/N into one folder) into manifest.json')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar')
    args = ap.parse_args(argv)
    try:
        plan = load_plan(args.plan)
        shard = parse_shard(args.shard) if args.shard else None
    except PlanError as e:
        print('generate: error: %s' % e, file=sys.stderr)
        return 2
    if args.jobs < 1:
        print('generate: error: --jobs must be >= 1', file=sys.stderr)
        return 2
    from badgr_learning.generate import runner
    if args.merge:
        from badgr_learning.generate import manifest as M
        merged, problems = M.merge(args.out, plan, runner.plan_dict(plan))
        for p in problems:
            print('MISSING: %s' % p, file=sys.stderr)
        if merged is not None:
            print('generate --merge: %d files, %d steps in %s'
                  % (len(merged['files']), merged['total_steps'], os.path.join(args.out, M.NAME)))
        return 1 if problems else 0
    if args.verify:
        if args.manifest:
            os.makedirs(args.out, exist_ok=True)
        elif not os.path.isdir(args.out):
            print('generate: error: --verify: no dataset folder %s' % args.out, file=sys.stderr)
            return 2
        problems = runner.verify(plan, args.out, jobs=args.jobs, shard=shard, manifest_path=args.manifest)
        for p in problems:
            print('MISMATCH: %s' % p, file=sys.stderr)
        print('generate --verify: %s' % ('%d problem(s)' % len(problems) if problems else
                                         'every file identical to the manifest and to its regeneration'))
        return 1 if problems else 0
    res = runner.generate(plan, args.out, jobs=args.jobs, shard=shard, progress=not args.no_progress)
    for f in res['failed']:
        print('FAILED: %s' % f['error'], file=sys.stderr)
    print('generate: %d generated, %d skipped (finished before), %d failed; %d steps in %s'
          % (len(res['generated']), len(res['skipped']), len(res['failed']),
             res['manifest'].get('total_steps', 0), args.out))
    return 1 if res['failed'] else 0
