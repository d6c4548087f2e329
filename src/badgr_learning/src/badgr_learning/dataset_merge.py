"""Datasets joined into one folder: each source's dataset files hard-linked (copied across file systems)
and one manifest.json listing all their entries, with the sources' manifests' sha256 (`merged_from`), so
that training reads datasets of several generate plans or exports (other label settings per world type)
as one."""
import glob
import os
import shutil

from badgr_learning import schema
from badgr_learning.fileio import read_json, sha256_file, write_json_atomic


def merge_datasets(src_dirs, out_dir):
    """Links every *.h5 of src_dirs into out_dir and writes its manifest.json; returns the manifest. Two
    sources with a file of the same name are refused (ValueError naming both)."""
    os.makedirs(out_dir, exist_ok=True)
    owner, entries, merged_from = {}, [], []
    for src in src_dirs:
        mpath = os.path.join(src, 'manifest.json')
        manifest = read_json(mpath)
        if not isinstance(manifest, dict) or manifest.get('format') != schema.MANIFEST_FORMAT:
            raise ValueError('%s: no dataset manifest (%s)' % (src, schema.MANIFEST_FORMAT))
        merged_from.append({'path': os.path.abspath(mpath), 'sha256': sha256_file(mpath)})
        for path in sorted(glob.glob(os.path.join(src, '*.h5'))):
            name = os.path.basename(path)
            if name in owner:
                raise ValueError('dataset file %s is in both %s and %s' % (name, owner[name], src))
            owner[name] = src
            _link(path, os.path.join(out_dir, name))
        entries += manifest['files']
    manifest = {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION, 'merged_from': merged_from,
                'files': sorted(entries, key=lambda e: e['file']),
                'total_steps': sum(int(e.get('steps', 0)) for e in entries)}
    write_json_atomic(os.path.join(out_dir, 'manifest.json'), manifest, sort_keys=True)
    return manifest


def _link(src, dst):
    if os.path.exists(dst):
        if os.path.samefile(src, dst):
            return
        os.remove(dst)
    try:
        os.link(src, dst)
    except OSError:
        shutil.copyfile(src, dst)
