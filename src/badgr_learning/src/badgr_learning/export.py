"""Bag -> labelled dataset export (Algorithm 1, lines 11-13 of the BADGR paper).

`export(bag_paths, out_dir, settings)` is a pure function of the bags and the settings: it writes one HDF5
file per bag (per-step arrays at 4 Hz, see README.md) and `manifest.json`, skips bags whose export with
the same settings already exists (by sha256), and reports bad bags without stopping the others.

Step k covers [t_k, t_k + dt) with t_k = t_0 + k dt, t_0 the first time every required stream has a
message. Per step: the newest image at or before t_k; the command executed over the step (time-weighted
mean of cmd_vel, up to the first command that is not forward); collision = a collision event true in
effect at t_k or received within the step; bumpiness = mean detector figure over the step, bumpy = a bumpy
flag in the step (or figure > bumpy_threshold_radps when that is set, for relabelling); pose from
odometry/filtered interpolated at t_k; newest GPS fix and compass heading. Steps are dropped (and
episodes broken) when the collector is not DRIVING at t_k, the command at t_k does not drive forward
(reverse, stop, in-place turn), an input is older than its gap limit, or the robot is still in the
collision the previous step ended with. A collision step is the last of its episode.
"""

import argparse
import dataclasses
import glob
import hashlib
import json
import multiprocessing
import os
import sys
import time

import numpy as np

from badgr_learning import __version__
from badgr_learning.bagio import BagError, STATE_DRIVING, STATE_FLIPPED, decode_image, read_streams

DATASET_FORMAT = 'badgr-dataset'
DATASET_VERSION = 1
MANIFEST_NAME = 'manifest.json'


@dataclasses.dataclass
class ExportSettings:
    """Everything the labels depend on (stored in every file's attrs and hashed for the skip check)."""
    rate_hz: float = 4.0                       # label rate; dt = 1 / rate_hz [Hz]
    image_height: int = 96                     # stored image height [px]
    image_width: int = 128                     # stored image width [px]
    time_source: str = 'bag'                   # 'bag' (record time) or 'header' (header stamps) [-]
    image_gap_s: float = 0.5                   # newest image older than this: step dropped [s]
    odometry_gap_s: float = 0.5                # newest odometry older than this: step dropped [s]
    cmd_gap_s: float = 1.0                     # newest cmd_vel older than this: step dropped [s]
    gps_max_age_s: float = 2.0                 # older GPS fix / heading: stored as NaN [s]
    min_linear_mps: float = 0.01               # cmd_vel linear below: not driving (reverse, stop, turn) [m/s]
    bumpy_threshold_radps: float = -1.0        # < 0: the detector's bumpy flag; else figure > this [rad/s]
    topics: dict = dataclasses.field(default_factory=lambda: {
        'image': 'camera/image_raw', 'cmd_vel': 'cmd_vel', 'odometry': 'odometry/filtered',
        'gps': 'navsat/fix', 'heading': 'compass/heading', 'collision': 'events/collision',
        'bumpiness': 'events/bumpiness', 'status': 'collector/status'})
    required: list = dataclasses.field(default_factory=lambda: [
        'image', 'cmd_vel', 'odometry', 'collision', 'bumpiness'])
    compression: str = 'lzf'                   # HDF5 filter for images: lzf, gzip or none [-]

    def validate(self):
        if not (self.rate_hz > 0):
            raise ValueError('rate_hz must be > 0, got %r' % self.rate_hz)
        if self.image_height <= 0 or self.image_width <= 0:
            raise ValueError('image size must be positive, got %dx%d' % (self.image_width, self.image_height))
        if self.time_source not in ('bag', 'header'):
            raise ValueError("time_source must be 'bag' or 'header', got %r" % self.time_source)
        for k in ('image_gap_s', 'odometry_gap_s', 'cmd_gap_s', 'gps_max_age_s'):
            if not getattr(self, k) > 0:
                raise ValueError('%s must be > 0, got %r' % (k, getattr(self, k)))
        unknown = set(self.required) - set(self.topics)
        if unknown:
            raise ValueError('required streams without a topic: %s' % sorted(unknown))
        for s in ('image', 'cmd_vel', 'odometry'):
            if s not in self.required:
                raise ValueError('stream %r cannot be optional' % s)
        if self.compression not in ('lzf', 'gzip', 'none'):
            raise ValueError('compression must be lzf, gzip or none, got %r' % self.compression)
        return self

    def to_dict(self):
        return dataclasses.asdict(self)

    def digest(self):
        return hashlib.sha256(json.dumps(self.to_dict(), sort_keys=True).encode()).hexdigest()

    @classmethod
    def from_dict(cls, d):
        names = {f.name for f in dataclasses.fields(cls)}
        bad = set(d) - names
        if bad:
            raise ValueError('unknown export settings: %s' % sorted(bad))
        return cls(**d).validate()


def sha256_file(path, bufsize=1 << 20):
    h = hashlib.sha256()
    with open(path, 'rb') as f:
        while True:
            b = f.read(bufsize)
            if not b:
                break
            h.update(b)
    return h.hexdigest()


def _latest(t, t_query):
    """Index of the newest sample at or before each query time (-1 if none)."""
    return np.searchsorted(t, t_query, side='right') - 1


def _any_in_step(t, flag, t0, dt):
    """Per step [t0_k, t0_k+dt): flag in effect at t0_k (newest sample <= t0_k) or any sample inside."""
    n = len(t0)
    out = np.zeros(n, bool)
    if len(t) == 0:
        return out
    i_eff = _latest(t, t0)
    out |= (i_eff >= 0) & (flag[np.maximum(i_eff, 0)] > 0.5)
    c = np.concatenate([[0], np.cumsum(flag > 0.5)])
    lo = np.searchsorted(t, t0, side='right')        # strictly after t0 (t0 itself is "in effect")
    hi = np.searchsorted(t, t0 + dt, side='left')
    out |= (c[hi] - c[lo]) > 0
    return out


def label_streams(s, settings):
    """Streams -> per-step label arrays (kept steps only) and counts of dropped steps by reason."""
    dt = 1.0 / settings.rate_hz
    req_t = {'image': s.image_t, 'cmd_vel': s.cmd_t, 'odometry': s.odom_t, 'collision': s.coll_t,
             'bumpiness': s.bump_t, 'gps': s.gps_t, 'heading': s.heading_t, 'status': s.status_t}
    starts = [req_t[k][0] for k in settings.required if len(req_t[k])]
    ends = [req_t[k][-1] for k in settings.required if len(req_t[k])]
    t_first, t_last = max(starts), min(ends)
    n = int(np.floor((t_last - t_first) / dt + 1e-9))  # whole steps only: [t_k, t_k + dt] inside the bag
    stats = {'grid_steps': max(n, 0), 'dropped_gap': 0, 'dropped_not_driving': 0, 'dropped_not_forward': 0,
             'dropped_in_collision': 0, 'collisions': 0, 'flips': 0, 'episodes': 0, 'steps': 0, 'bumpy': 0}
    if n <= 0:
        return None, stats
    k = np.arange(n)
    t0 = t_first + k * dt

    # inputs fresh enough
    i_img = _latest(s.image_t, t0)
    i_odo = _latest(s.odom_t, t0)
    i_cmd = _latest(s.cmd_t, t0)
    gap = ((i_img < 0) | (t0 - s.image_t[np.maximum(i_img, 0)] > settings.image_gap_s)
           | (i_odo < 0) | (t0 - s.odom_t[np.maximum(i_odo, 0)] > settings.odometry_gap_s)
           | (i_cmd < 0) | (t0 - s.cmd_t[np.maximum(i_cmd, 0)] > settings.cmd_gap_s))
    # the next odometry sample must also be close (interpolation across a hole is not a pose)
    i_odo_next = np.minimum(i_odo + 1, len(s.odom_t) - 1)
    gap |= (s.odom_t[i_odo_next] - t0 > settings.odometry_gap_s)

    # collector state in effect at t_k
    if len(s.status_t):
        i_st = _latest(s.status_t, t0)
        state = np.where(i_st >= 0, s.status[np.maximum(i_st, 0), 0], -1)
        not_driving = state != STATE_DRIVING
        flipped_state = state == STATE_FLIPPED
    else:
        not_driving = np.zeros(n, bool)
        flipped_state = np.zeros(n, bool)
    min_lin = settings.min_linear_mps
    not_forward = s.cmd[np.maximum(i_cmd, 0), 0] < min_lin

    # executed command: time-weighted mean over [t_k, t_k + dt), cut at the first command that does not
    # drive forward (the reset manoeuvre after a collision starts inside the collision step)
    commands = np.zeros((n, 2), np.float64)
    for j in range(n):
        a, b = t0[j], t0[j] + dt
        i = max(i_cmd[j], 0)
        acc = np.zeros(2)
        tot = 0.0
        cur_t = a
        while True:
            nxt = s.cmd_t[i + 1] if i + 1 < len(s.cmd_t) else np.inf
            seg_end = min(nxt, b)
            if s.cmd[i, 0] < min_lin and tot > 0.0:
                break
            acc += s.cmd[i] * (seg_end - cur_t)
            tot += seg_end - cur_t
            if nxt >= b:
                break
            cur_t = nxt
            i += 1
        commands[j] = acc / tot if tot > 0 else s.cmd[max(i_cmd[j], 0)]

    collision = _any_in_step(s.coll_t, s.coll[:, 0], t0, dt) if len(s.coll_t) else np.zeros(n, bool)
    flip = _any_in_step(s.coll_t, s.coll[:, 1], t0, dt) if len(s.coll_t) else np.zeros(n, bool)

    # bumpiness: mean figure of the samples inside the step (the one in effect if none)
    if len(s.bump_t):
        lo = np.searchsorted(s.bump_t, t0, side='left')
        hi = np.searchsorted(s.bump_t, t0 + dt, side='left')
        c = np.concatenate([[0.0], np.cumsum(s.bump[:, 0])])
        cnt = hi - lo
        i_b = _latest(s.bump_t, t0)
        eff = np.where(i_b >= 0, s.bump[np.maximum(i_b, 0), 0], np.nan)
        bumpiness = np.where(cnt > 0, (c[hi] - c[lo]) / np.maximum(cnt, 1), eff)
        if settings.bumpy_threshold_radps >= 0:
            bumpy = np.nan_to_num(bumpiness, nan=0.0) > settings.bumpy_threshold_radps
        else:
            bumpy = _any_in_step(s.bump_t, s.bump[:, 1], t0, dt)
    else:
        bumpiness = np.full(n, np.nan)
        bumpy = np.zeros(n, bool)

    # pose: odometry interpolated at t_k (yaw unwrapped first)
    yaw_u = np.unwrap(s.odom[:, 2])
    x = np.interp(t0, s.odom_t, s.odom[:, 0])
    y = np.interp(t0, s.odom_t, s.odom[:, 1])
    yaw = np.interp(t0, s.odom_t, yaw_u)
    yaw = (yaw + np.pi) % (2 * np.pi) - np.pi

    def newest(tt, vals, width):
        out = np.full((n, width), np.nan)
        if len(tt):
            i = _latest(tt, t0)
            ok = (i >= 0) & (t0 - tt[np.maximum(i, 0)] <= settings.gps_max_age_s)
            out[ok] = vals[i[ok]].reshape(-1, width)
        return out
    gps = newest(s.gps_t, s.gps, 3)
    heading = newest(s.heading_t, s.heading, 1)[:, 0]

    # step selection and episodes
    keep = np.zeros(n, bool)
    episode = np.full(n, -1, np.int64)
    ep = -1
    prev_kept = -2
    for j in range(n):
        if gap[j]:
            stats['dropped_gap'] += 1
        elif not_driving[j] or flipped_state[j]:
            stats['dropped_not_driving'] += 1
        elif not_forward[j]:
            stats['dropped_not_forward'] += 1
        elif collision[j] and j > 0 and collision[j - 1]:
            # still in the collision that an earlier step already recorded
            stats['dropped_in_collision'] += 1
        else:
            keep[j] = True
            if prev_kept != j - 1 or collision[prev_kept]:
                ep += 1
            episode[j] = ep
            prev_kept = j
            stats['collisions'] += int(collision[j])
            stats['flips'] += int(flip[j])

    idx = np.nonzero(keep)[0]
    if len(idx) == 0:
        return None, stats
    ep_k = episode[idx]
    done = np.ones(len(idx), bool)
    done[:-1] = ep_k[1:] != ep_k[:-1]
    stats['episodes'] = int(ep_k.max() + 1)
    stats['steps'] = int(len(idx))
    stats['bumpy'] = int(bumpy[idx].sum())
    arrays = {
        'image_index': i_img[idx],
        'commands': commands[idx].astype(np.float32),
        'collision': collision[idx],
        'bumpy': bumpy[idx],
        'bumpiness': bumpiness[idx].astype(np.float32),
        'position': np.stack([x[idx], y[idx]], axis=1),
        'yaw': yaw[idx],
        'gps': gps[idx],
        'heading': heading[idx],
        'stamp': t0[idx],
        'image_stamp': s.image_header_t[i_img[idx]],
        'step_index': k[idx].astype(np.int32),
        'episode': ep_k.astype(np.int32),
        'done': done,
    }
    return arrays, stats


def export_bag(bag_path, out_path, settings, sha256=None):
    """Export one bag to out_path (written to a temporary name and renamed on success)."""
    import h5py
    import cv2
    cv2.setNumThreads(1)
    settings.validate()
    name = os.path.basename(bag_path)
    sha256 = sha256 or sha256_file(bag_path)
    s = read_streams(bag_path, settings.topics, settings.required, settings.time_source)
    if settings.time_source == 'bag' and len(s.image_t) > 10:
        span_bag = s.image_bag_t[-1] - s.image_bag_t[0]
        span_hdr = s.image_header_t[-1] - s.image_header_t[0]
        if span_bag > 1.0 and abs(span_hdr / span_bag - 1.0) > 0.1:
            raise BagError('%s: image header stamps span %.1f s but record times %.1f s: the bag was '
                           'recorded on another clock (use_sim_time not set?); export with time_source '
                           'header' % (name, span_hdr, span_bag))
    arrays, stats = label_streams(s, settings)
    h, w = settings.image_height, settings.image_width
    if arrays is None:
        # no usable step (e.g. the last split, after the collector is DONE): an empty file, so the bag is
        # skipped next time and listed in the manifest with 0 steps
        arrays = {'image_index': np.zeros(0, np.int64), 'commands': np.zeros((0, 2), np.float32),
                  'collision': np.zeros(0, bool), 'bumpy': np.zeros(0, bool),
                  'bumpiness': np.zeros(0, np.float32), 'position': np.zeros((0, 2)), 'yaw': np.zeros(0),
                  'gps': np.zeros((0, 3)), 'heading': np.zeros(0), 'stamp': np.zeros(0),
                  'image_stamp': np.zeros(0), 'step_index': np.zeros(0, np.int32),
                  'episode': np.zeros(0, np.int32), 'done': np.zeros(0, bool)}
    n = len(arrays['stamp'])
    images = np.empty((n, h, w, 3), np.uint8)
    for j, i in enumerate(arrays.pop('image_index')):
        images[j] = decode_image(s.image_pytype, s.image_raw[i], h, w, name)
    tmp = os.path.join(os.path.dirname(out_path) or '.',
                       '.%s.tmp-%d' % (os.path.basename(out_path), os.getpid()))
    comp = None if settings.compression == 'none' else settings.compression
    try:
        # no object times (root group included), so the same bag and settings give the same bytes
        fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
        fcpl.set_obj_track_times(False)
        with h5py.File(h5py.h5f.create(tmp.encode(), h5py.h5f.ACC_TRUNC, fcpl=fcpl)) as f:
            f.create_dataset('image', data=images, chunks=(1, h, w, 3) if n else None,
                             compression=comp if n else None, track_times=False)
            for key, val in arrays.items():
                f.create_dataset(key, data=val, track_times=False)
            f.attrs['format'] = DATASET_FORMAT
            f.attrs['version'] = DATASET_VERSION
            f.attrs['source_bag'] = name
            f.attrs['source_sha256'] = sha256
            f.attrs['source_duration_s'] = float(s.duration_s)
            f.attrs['source_messages'] = int(s.message_count)
            f.attrs['source_topics'] = json.dumps(s.topics, sort_keys=True)
            f.attrs['image_encoding_in'] = s.image_type or ''
            f.attrs['rate_hz'] = settings.rate_hz
            f.attrs['dt'] = 1.0 / settings.rate_hz
            f.attrs['settings'] = json.dumps(settings.to_dict(), sort_keys=True)
            f.attrs['settings_sha256'] = settings.digest()
            f.attrs['stats'] = json.dumps(stats, sort_keys=True)
            f.attrs['software'] = 'badgr_learning %s' % __version__
        os.replace(tmp, out_path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return stats


def _existing_matches(out_path, sha256, digest):
    import h5py
    try:
        with h5py.File(out_path, 'r') as f:
            return f.attrs.get('source_sha256') == sha256 and f.attrs.get('settings_sha256') == digest
    except Exception:
        return False


def _work(job):
    bag_path, out_path, settings_dict = job
    settings = ExportSettings.from_dict(settings_dict)
    t = time.time()
    try:
        sha = sha256_file(bag_path)
        if os.path.exists(out_path) and _existing_matches(out_path, sha, settings.digest()):
            return {'bag': bag_path, 'status': 'skipped', 'out': out_path}
        stats = export_bag(bag_path, out_path, settings, sha)
        return {'bag': bag_path, 'status': 'exported', 'out': out_path, 'stats': stats,
                'seconds': time.time() - t}
    except BagError as e:
        return {'bag': bag_path, 'status': 'failed', 'error': str(e)}
    except Exception as e:  # anything else is still one bag's failure, named
        return {'bag': bag_path, 'status': 'failed',
                'error': '%s: %s: %s' % (os.path.basename(bag_path), type(e).__name__, e)}


def find_bags(paths):
    """Bag files from files and directories (recursively); `*.bag.active` (still recording) is ignored."""
    bags = []
    for p in paths:
        if os.path.isdir(p):
            bags += sorted(glob.glob(os.path.join(p, '**', '*.bag'), recursive=True))
        elif os.path.isfile(p):
            bags.append(p)
        else:
            raise FileNotFoundError('no such bag or directory: %s' % p)
    seen = {}
    for b in bags:
        stem = os.path.splitext(os.path.basename(b))[0]
        if stem in seen and os.path.abspath(seen[stem]) != os.path.abspath(b):
            raise ValueError('two bags share the name %s (%s, %s): rename one' % (stem, seen[stem], b))
        seen[stem] = b
    return sorted(set(bags), key=lambda b: os.path.basename(b))


def write_manifest(out_dir):
    """manifest.json: every dataset file in out_dir with its provenance; deterministic (no times)."""
    import h5py
    files = []
    for p in sorted(glob.glob(os.path.join(out_dir, '*.h5'))):
        with h5py.File(p, 'r') as f:
            if f.attrs.get('format') != DATASET_FORMAT:
                continue
            files.append({'file': os.path.basename(p), 'source_bag': str(f.attrs['source_bag']),
                          'source_sha256': str(f.attrs['source_sha256']),
                          'settings_sha256': str(f.attrs['settings_sha256']),
                          'stats': json.loads(f.attrs['stats']), 'steps': int(f['stamp'].shape[0])})
    manifest = {'format': 'badgr-dataset-manifest', 'version': DATASET_VERSION,
                'software': 'badgr_learning %s' % __version__, 'files': files,
                'total_steps': sum(f['steps'] for f in files)}
    tmp = os.path.join(out_dir, '.%s.tmp-%d' % (MANIFEST_NAME, os.getpid()))
    with open(tmp, 'w') as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
        f.write('\n')
    os.replace(tmp, os.path.join(out_dir, MANIFEST_NAME))
    return manifest


def export(bag_paths, out_dir, settings=None, jobs=None, progress=True):
    """Export bags (files or directories) into out_dir. Returns {'exported', 'skipped', 'failed', ...}."""
    settings = (settings or ExportSettings()).validate()
    bags = find_bags(bag_paths)
    os.makedirs(out_dir, exist_ok=True)
    job_list = [(b, os.path.join(out_dir, os.path.splitext(os.path.basename(b))[0] + '.h5'),
                 settings.to_dict()) for b in bags]
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(job_list) or 1))
    results = []
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(job_list), unit='bag', desc='export')
    if jobs == 1:
        it = map(_work, job_list)
        pool = None
    else:
        pool = multiprocessing.get_context('fork').Pool(jobs)
        it = pool.imap_unordered(_work, job_list)
    try:
        for r in it:
            results.append(r)
            if bar is not None:
                bar.update(1)
                if r['status'] == 'failed':
                    bar.write('FAILED %s' % r['error'])
    finally:
        if pool is not None:
            pool.close()
            pool.join()
        if bar is not None:
            bar.close()
    manifest = write_manifest(out_dir)
    results.sort(key=lambda r: os.path.basename(r['bag']))
    return {'exported': [r for r in results if r['status'] == 'exported'],
            'skipped': [r for r in results if r['status'] == 'skipped'],
            'failed': [r for r in results if r['status'] == 'failed'],
            'manifest': manifest}


def main(argv=None):
    ap = argparse.ArgumentParser(prog='export', description='Export rosbags to a BADGR HDF5 dataset.')
    ap.add_argument('bags', nargs='+', metavar='BAG_OR_DIR', help='bag files or directories of bags')
    ap.add_argument('--out', required=True, metavar='DATASET_DIR', help='output dataset directory')
    ap.add_argument('--jobs', type=int, default=0, help='parallel processes (default: all cores)')
    ap.add_argument('--settings', metavar='YAML', help='export settings overrides (see README)')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar')
    args = ap.parse_args(argv)
    settings = ExportSettings()
    if args.settings:
        import yaml
        with open(args.settings) as f:
            d = yaml.safe_load(f) or {}
        merged = settings.to_dict()
        merged.update(d)
        settings = ExportSettings.from_dict(merged)
    try:
        res = export(args.bags, args.out, settings, jobs=args.jobs or None, progress=not args.no_progress)
    except (ValueError, FileNotFoundError) as e:
        print('export: error: %s' % e, file=sys.stderr)
        return 2
    for r in res['failed']:
        print('FAILED: %s' % r['error'], file=sys.stderr)
    empty = [r for r in res['exported'] if r['stats']['steps'] == 0]
    for r in empty:
        print('EMPTY: %s: no usable steps (%s)' % (os.path.basename(r['bag']),
                                                   json.dumps(r['stats'], sort_keys=True)), file=sys.stderr)
    print('export: %d exported (%d empty), %d skipped (already exported), %d failed; %d steps in %s'
          % (len(res['exported']), len(empty), len(res['skipped']), len(res['failed']),
             res['manifest']['total_steps'], args.out))
    return 1 if res['failed'] else 0
