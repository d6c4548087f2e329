"""The run over a plan's worlds: `generate(plan, out_dir, jobs, shard)` (resumable per world, a disk-space
check before each, a progress bar with ETA, worlds in parallel processes of one thread each) and
`verify(plan, out_dir, shard)` (every file against the manifest, and recomputed).

Each world is one process's job (`run_world`): its file and manifest entry, or a failure naming it; the
other worlds go on. The manifest is written by the parent after each finished world.
"""
import os
import shutil
import tempfile
import time

from badgr_learning.generate import manifest as M
from badgr_learning.generate.plan import shard_runs

#: headroom over a world's uncompressed images before it starts [bytes]
DISK_MARGIN_BYTES = 64 << 20
#: one thread per process: jobs are the parallelism (OpenMP, OpenCV, Mesa's llvmpipe rasteriser)
ONE_THREAD_ENV = {'OMP_NUM_THREADS': '1', 'OPENBLAS_NUM_THREADS': '1', 'MKL_NUM_THREADS': '1',
                  'LP_NUM_THREADS': '1'}


class DiskSpaceError(OSError):
    """Too little free space for the next world's file."""


def plan_dict(plan):
    """The plan as data (its runs and overrides): what the manifest's plan_sha256 hashes."""
    return {'runs': [r.run_dict() for r in plan.runs], 'sim': plan.sim, 'collector': plan.collector,
            'export': plan.export}


def images_bytes(duration_s, settings):
    """Every label step's image of duration_s of sim time, uncompressed [bytes]: a file's upper bound."""
    steps = int(duration_s * settings.rate_hz) + 1
    return steps * settings.image_height * settings.image_width * 3


def bytes_needed(run, settings):
    """Upper bound of a run's file: every label step's image uncompressed, plus the margin."""
    return images_bytes(run.duration_s, settings) + DISK_MARGIN_BYTES


def check_disk(out_dir, run, settings):
    """Raise DiskSpaceError (naming the folder, the need and the free space) if the run may not fit."""
    need = bytes_needed(run, settings)
    free = shutil.disk_usage(out_dir).free
    if free < need:
        raise DiskSpaceError('not enough disk space for world %s in %s: %.0f MB free, up to %.0f MB needed '
                             '(%.0f s at %g Hz of %dx%d images); free some space or --out elsewhere'
                             % (run.name, out_dir, free / 1e6, need / 1e6, run.duration_s, settings.rate_hz,
                                settings.image_width, settings.image_height))


def run_world(run, plan, out_dir, progress=None):
    """Generate one run's file in out_dir. Returns its manifest entry and the run's summary."""
    import cv2
    from badgr_drivers.params import thresholds
    from badgr_learning.generate.detectors import RunDetectors, detector_thresholds
    from badgr_learning.generate.world_run import WorldRun
    from badgr_learning.generate.writer import write_run
    from badgr_learning.profile import load_profile
    from badgr_learning.settings import ExportSettings
    cv2.setNumThreads(1)
    settings = ExportSettings.from_dict(plan.export)
    check_disk(out_dir, run, settings)
    profile = load_profile('sim')
    config = thresholds()
    wr = WorldRun(run, plan, settings, profile,
                  lambda on_c, on_b: RunDetectors(run.detector, profile, on_c, on_b, config=config),
                  progress=progress)
    t0 = time.monotonic()
    streams, frames, summary = wr.run()
    entry = write_run(os.path.join(out_dir, M.file_name(run)), run, plan, streams, frames, settings,
                      detectors=detector_thresholds(run.detector, config))
    summary['wall_s'] = time.monotonic() - t0
    return entry, summary


def _attempt(run, plan, out_dir, progress=None):
    """run_world as a result: generated (entry, summary) or failed (the error, naming the world)."""
    try:
        entry, summary = run_world(run, plan, out_dir, progress)
        return {'run': run.name, 'status': 'generated', 'entry': entry, 'summary': summary}
    except Exception as e:   # one world's failure, named; the others go on
        return {'run': run.name, 'status': 'failed', 'error': '%s: %s: %s' % (run.name, type(e).__name__, e)}


def _job(args):
    return _attempt(*args)


def _pool(jobs):
    """A pool of `jobs` spawned processes (no GL or thread state inherited: the caller may have rendered),
    one thread each, one world each (a fresh renderer per world).

    A spawned child takes this process's sys.path, in which catkin's devel-space packages have put their
    source folders first once imported: the child would then find a package's source folder (badgr_drivers
    without its built binding) before its devel-space shim. PYTHONPATH's entries go first again, the order
    a fresh interpreter of this environment has."""
    import multiprocessing
    import sys
    env_path = [p for p in os.environ.get('PYTHONPATH', '').split(os.pathsep) if p]
    sys.path[:] = env_path + [p for p in sys.path if p not in env_path]
    for k, v in ONE_THREAD_ENV.items():
        os.environ.setdefault(k, v)
    return multiprocessing.get_context('spawn').Pool(jobs, maxtasksperchild=1)


def generate(plan, out_dir, jobs=1, shard=None, progress=True, log=print):
    """Generate the plan's runs (of one shard) into out_dir; finished worlds are skipped.
    Returns {'generated': [...], 'skipped': [...], 'failed': [...], 'manifest': manifest}."""
    os.makedirs(out_dir, exist_ok=True)
    runs = shard_runs(plan.runs, shard) if shard else list(plan.runs)
    man = M.load(out_dir, shard)
    from badgr_drivers.params import thresholds
    from badgr_learning.generate.detectors import detector_thresholds
    config = thresholds()      # detectors.yaml read once, not once per run
    now = {d: detector_thresholds(d, config) for d in {r.detector for r in runs}}
    skipped = [r for r in runs if M.done(man, r, plan, out_dir, now[r.detector])]
    todo = [r for r in runs if r not in skipped]
    results = []
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=sum(r.duration_s for r in todo), unit='sim s', desc='generate', smoothing=0.05)
    base = [0.0]     # sim seconds of the finished runs

    def inline_progress(t):
        bar.n = base[0] + t
        bar.refresh()
    try:
        if jobs <= 1 or len(todo) <= 1:
            it = (_attempt(r, plan, out_dir, inline_progress if bar is not None else None) for r in todo)
            pool = None
        else:
            pool = _pool(min(jobs, len(todo)))
            it = pool.imap_unordered(_job, [(r, plan, out_dir) for r in todo])
        try:
            for res in it:
                results.append(res)
                dur = next(r.duration_s for r in todo if r.name == res['run'])
                if res['status'] == 'generated':
                    man = M.store(out_dir, man, res['entry'], plan_dict(plan), shard)
                    s = res['summary']
                    msg = ('%s: %d steps, %d collisions, %d flips, %.0f sim s in %.0f s wall (%.1fx)'
                           % (res['run'], res['entry']['steps'], res['entry']['stats']['collisions'],
                              s['flips'], s['sim_s'], s['wall_s'], s['sim_s'] / max(s['wall_s'], 1e-9)))
                else:
                    msg = 'FAILED %s' % res['error']
                if bar is not None:
                    base[0] += dur
                    bar.n = base[0]
                    bar.refresh()
                    bar.write(msg)
                else:
                    log(msg)
        finally:
            if pool is not None:
                pool.close()
                pool.join()
    finally:
        if bar is not None:
            bar.close()
    return {'generated': [r for r in results if r['status'] == 'generated'], 'skipped': skipped,
            'failed': [r for r in results if r['status'] == 'failed'], 'manifest': man}


def verify(plan, out_dir, jobs=1, shard=None, log=print, manifest_path=None):
    """Check every run of the plan (shard) against the manifest: its file's sha256 as stored, and the file
    regenerated from the plan into a scratch folder byte-identical. With manifest_path (a manifest kept
    elsewhere, e.g. committed beside its plan) only the regenerated files are compared with it, and
    out_dir is just the scratch space. Returns the list of problems."""
    runs = shard_runs(plan.runs, shard) if shard else list(plan.runs)
    if manifest_path:
        from badgr_learning.fileio import read_json
        m = read_json(manifest_path)
        if not isinstance(m, dict) or 'files' not in m:
            return ['%s: not a dataset manifest' % manifest_path]
        files = M.entries(m)
    else:
        files = M.entries(M.load(out_dir, shard))
    problems = []
    todo = []
    for r in runs:
        e = files.get(M.file_name(r))
        if e is None:
            problems.append('%s: not in the manifest (not generated yet?)' % r.name)
            continue
        if e.get('source_sha256') != r.digest(plan):
            problems.append('%s: the manifest entry was made from another plan entry' % r.name)
            continue
        why = None if manifest_path else M.compare(e, os.path.join(out_dir, e['file']))
        if why:
            problems.append(why)
        todo.append(r)
    scratch = tempfile.mkdtemp(prefix='.verify-', dir=out_dir)
    try:
        res = generate(plan.__class__(plan.source, plan.camera, todo, plan.sim, plan.collector, plan.export),
                       scratch, jobs=jobs, progress=False, log=lambda m: None)
        for f in res['failed']:
            problems.append('regenerating %s' % f['error'])
        for g in res['generated']:
            e = files[g['entry']['file']]
            if g['entry']['sha256'] != e['sha256']:
                problems.append('%s: regenerated sha256 %s, manifest %s' % (
                    g['entry']['file'], g['entry']['sha256'][:12], e['sha256'][:12]))
            else:
                log('%s: regenerated, identical (sha256 %s)' % (g['entry']['file'], e['sha256'][:12]))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return problems
