"""The generated dataset's manifest: export's manifest format (`badgr-dataset-manifest`, the files with
their provenance and stats) plus each file's sha256 and run, and the plan's sha256. Written after every
finished world (atomically, sorted by file, no times), so an interrupted run resumes where it stopped.

`merge(out_dir, plan, plan_dict)`: the shards' manifests of one folder joined into manifest.json.
`done(manifest, run, plan, out_dir)`: a run is finished when its entry has the run's spec digest and its
file on disk still has the entry's sha256. `compare(entry, path)`: None, or why a file differs from its
entry (`generate --verify`).
"""
import glob
import os

from badgr_learning import __version__, schema
from badgr_learning.fileio import read_json, sha256_file, sha256_json, write_json_atomic

NAME = 'manifest.json'


def manifest_name(shard=None):
    """manifest.json, or manifest.shard-K-of-N.json for one shard of a plan (shards may share a folder)."""
    if shard is None or shard[1] == 1:
        return NAME
    return 'manifest.shard-%d-of-%d.json' % shard


def load(out_dir, shard=None):
    """The manifest in out_dir (a new, empty one if there is none or it is unreadable)."""
    m = read_json(os.path.join(out_dir, manifest_name(shard)))
    if not isinstance(m, dict) or m.get('format') != schema.MANIFEST_FORMAT or 'files' not in m:
        return {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION, 'files': []}
    return m


def entries(manifest):
    """{file name: entry}."""
    return {e['file']: e for e in manifest['files']}


def store(out_dir, manifest, entry, plan_dict, shard=None):
    """Add or replace entry (by file) and write the manifest atomically."""
    files = entries(manifest)
    files[entry['file']] = entry
    manifest = {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION,
                'software': 'badgr_learning %s' % __version__, 'generator': 'badgr_learning generate',
                'plan_sha256': sha256_json(plan_dict), 'files': [files[k] for k in sorted(files)],
                'total_steps': sum(files[k]['steps'] for k in files)}
    write_json_atomic(os.path.join(out_dir, manifest_name(shard)), manifest, sort_keys=True)
    return manifest


def file_name(run):
    return run.name + '.h5'


def done(manifest, run, plan, out_dir, detectors=None):
    """True if run's file is finished: its entry has the run's digest, the file still its sha256, and (given
    ``detectors``, the thresholds the run would be labelled with now) the entry records the same thresholds.
    An entry that records none (files made before the record existed) is kept: its thresholds are unknown,
    and a regeneration must then be asked for by removing the file."""
    e = entries(manifest).get(file_name(run))
    if e is None or e.get('source_sha256') != run.digest(plan):
        return False
    if detectors is not None and 'detectors' in e and e['detectors'] != detectors:
        return False
    return compare(e, os.path.join(out_dir, e['file'])) is None


def compare(entry, path):
    """None if the file at path has the entry's sha256, else why not."""
    if not os.path.isfile(path):
        return '%s: missing' % os.path.basename(path)
    got = sha256_file(path)
    if got != entry['sha256']:
        return '%s: sha256 %s, manifest %s' % (os.path.basename(path), got[:12], entry['sha256'][:12])
    return None


def merge(out_dir, plan, plan_dict):
    """Join the shard manifests (manifest.shard-K-of-N.json) in out_dir into manifest.json. Returns (the
    merged manifest or None, problems): every run of the plan must have an entry made from its plan entry
    and a file with the entry's sha256; on any problem nothing is written."""
    entries_by_file = {}
    for path in sorted(glob.glob(os.path.join(out_dir, 'manifest.shard-*-of-*.json'))):
        m = read_json(path)
        if isinstance(m, dict):
            entries_by_file.update(entries(m))
    problems = []
    for run in plan.runs:
        e = entries_by_file.get(file_name(run))
        if e is None:
            problems.append('%s: in no shard manifest of %s' % (run.name, out_dir))
        elif e.get('source_sha256') != run.digest(plan):
            problems.append('%s: its shard entry was made from another plan entry' % run.name)
        else:
            why = compare(e, os.path.join(out_dir, e['file']))
            if why:
                problems.append(why)
    if problems:
        return None, problems
    manifest = {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION, 'files': []}
    for run in plan.runs:
        manifest = store(out_dir, manifest, entries_by_file[file_name(run)], plan_dict)
    return manifest, []
