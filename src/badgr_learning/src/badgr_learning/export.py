"""Bag -> labelled dataset export: the HDF5 files, the manifest, and the run over many bags.

`export(bag_paths, out_dir, settings)` is a pure function of the bags and the settings
(badgr_learning.settings): it writes one HDF5 file per bag (the per-step arrays of badgr_learning.labels at
4 Hz, see README.md) and `manifest.json`, skips bags whose export with the same settings already exists (by
sha256), and reports bad bags without stopping the others. `main` is `rosrun badgr_learning export`
(with `--check`: badgr_learning.check).
"""

import argparse
import glob
import json
import multiprocessing
import os
import sys
import time

import numpy as np

from badgr_learning import __version__, camera, schema
from badgr_learning.bagio import BagError, decode_image, read_streams
from badgr_learning.fileio import sha256_file, write_json_atomic
from badgr_learning.labels import apply_time_base, label_streams, low_yield_warning
from badgr_learning.settings import ExportSettings, load_settings

MANIFEST_NAME = 'manifest.json'


def export_bag(bag_path, out_path, settings, sha256=None):
    """Export one bag to out_path (written to a temporary name and renamed on success)."""
    import cv2
    cv2.setNumThreads(1)
    settings.validate()
    name = os.path.basename(bag_path)
    sha256 = sha256 or sha256_file(bag_path)
    s = read_streams(bag_path, settings.topics, settings.required, settings.time_source)
    offset = apply_time_base(s, settings, name)
    arrays, stats = label_streams(s, settings)
    stats['header_offset_s'] = offset
    h, w = settings.image_height, settings.image_width
    if arrays is None:
        # no usable step (e.g. the last split, after the collector is DONE): an empty file, so the bag is
        # skipped next time and listed in the manifest with 0 steps
        arrays = dict(schema.empty_arrays(), image_index=np.zeros(0, np.int64))
    n = len(arrays['stamp'])
    images = np.empty((n, h, w, 3), np.uint8)
    for j, i in enumerate(arrays.pop('image_index')):
        images[j] = decode_image(s.image_pytype, s.image_raw[i], h, w, name)
    attrs = {'source_bag': name, 'source_sha256': sha256, 'source_duration_s': float(s.duration_s),
             'source_messages': int(s.message_count), 'source_topics': json.dumps(s.topics, sort_keys=True),
             'image_encoding_in': s.image_type or ''}
    cam = bag_camera(s)
    if cam is not None:
        attrs['camera'] = json.dumps(cam, sort_keys=True)
    write_file(out_path, images, arrays, settings, stats, attrs)
    return stats


def bag_camera(streams):
    """The camera of a bag (badgr_learning.camera) from its first CameraInfo beside the image topic; None
    without one, or when its distortion_model says nothing about the lens (the file then counts as
    pinhole)."""
    info = streams.camera_info
    if info is None:
        return None
    return camera.from_camera_info(info['distortion_model'], info['width'], info['fx'])


def write_file(out_path, images, arrays, settings, stats, source_attrs):
    """One dataset file at out_path (written to a temporary name and renamed on success): the arrays and
    images in the schema, the source's attributes, and the settings' and stats' (rate_hz, dt, settings,
    settings_sha256, stats, software). Export and generate write through this."""
    import h5py
    tmp = os.path.join(os.path.dirname(out_path) or '.',
                       '.%s.tmp-%d' % (os.path.basename(out_path), os.getpid()))
    comp = None if settings.compression == 'none' else settings.compression
    attrs = dict(source_attrs)
    attrs.update({'rate_hz': settings.rate_hz, 'dt': 1.0 / settings.rate_hz,
                  'settings': json.dumps(settings.to_dict(), sort_keys=True),
                  'settings_sha256': settings.digest(), 'stats': json.dumps(stats, sort_keys=True),
                  'software': 'badgr_learning %s' % __version__})
    try:
        # no object times (root group included), so the same input and settings give the same bytes
        fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
        fcpl.set_obj_track_times(False)
        with h5py.File(h5py.h5f.create(tmp.encode(), h5py.h5f.ACC_TRUNC, fcpl=fcpl)) as f:
            schema.write(f, images, arrays, attrs, compression=comp)
        os.replace(tmp, out_path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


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
            if f.attrs.get('format') != schema.FORMAT:
                continue
            files.append({'file': os.path.basename(p), 'source_bag': str(f.attrs['source_bag']),
                          'source_sha256': str(f.attrs['source_sha256']),
                          'settings_sha256': str(f.attrs['settings_sha256']),
                          'stats': json.loads(f.attrs['stats']), 'steps': int(f['stamp'].shape[0])})
            if 'camera' in f.attrs:   # the bag's CameraInfo (absent: no CameraInfo, counts as pinhole)
                files[-1]['camera'] = json.loads(f.attrs['camera'])
            else:   # a generated file: its run (camera, world, detector) as generate's manifest has it
                run = (schema.generate_record(f) or {}).get('run')   # (camera.of_entry)
                if run:
                    files[-1]['run'] = run
    manifest = {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION,
                'software': 'badgr_learning %s' % __version__, 'files': files,
                'total_steps': sum(f['steps'] for f in files)}
    write_json_atomic(os.path.join(out_dir, MANIFEST_NAME), manifest, sort_keys=True)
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
    ap.add_argument('--out', metavar='DATASET_DIR', help='output dataset directory (required unless --check)')
    ap.add_argument('--check', action='store_true',
                    help='only report, per bag, the streams found (topic, type, rate, span, header-record '
                         'offset) and every problem; writes nothing; exit 1 if any bag has a problem')
    ap.add_argument('--robot', metavar='PROFILE',
                    help='robot profile (sim, jackal, generic or a YAML path): its topic names are the '
                         'defaults')
    ap.add_argument('--jobs', type=int, default=0, help='parallel processes (default: all cores)')
    ap.add_argument('--settings', metavar='YAML', help='export settings overrides (see README)')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar')
    args = ap.parse_args(argv)
    try:
        settings, profile = load_settings(args.settings, args.robot)
    except ValueError as e:
        print('export: error: %s' % e, file=sys.stderr)
        return 2
    if args.check:
        try:
            bags = find_bags(args.bags)
        except (ValueError, FileNotFoundError) as e:
            print('export: error: %s' % e, file=sys.stderr)
            return 2
        from badgr_learning.check import check_bag, format_check
        bad = 0
        for b in bags:
            res = check_bag(b, settings, profile)
            print(format_check(res))
            bad += bool(res['problems'])
        print('export --check: %d bag%s, %d with problems' % (len(bags), '' if len(bags) == 1 else 's', bad))
        return 1 if bad else 0
    if not args.out:
        print('export: error: --out DATASET_DIR is required (or --check)', file=sys.stderr)
        return 2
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
    for r in res['exported']:
        if r['stats'].get('header_offset_s') is not None and settings.time_source == 'header':
            print('%s: header stamps run %+.3f s from record time%s' % (
                os.path.basename(r['bag']), r['stats']['header_offset_s'],
                ' (cmd_vel shifted by it)' if abs(r['stats']['header_offset_s']) > 0.05 else ''))
        w = low_yield_warning(os.path.basename(r['bag']), r['stats']) if r['stats']['steps'] else None
        if w:
            print(w, file=sys.stderr)
    print('export: %d exported (%d empty), %d skipped (already exported), %d failed; %d steps in %s'
          % (len(res['exported']), len(empty), len(res['skipped']), len(res['failed']),
             res['manifest']['total_steps'], args.out))
    return 1 if res['failed'] else 0
