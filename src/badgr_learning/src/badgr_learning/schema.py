"""The dataset file (one HDF5 file per bag, README.md "Export") in one place: written by export, read by
dataset and train, made by the tests' fixtures.

Per-step arrays of N steps (STEP_ARRAYS: dtype and shape after N), `image` [N, H, W, 3] uint8 RGB, and
attributes: `format` FORMAT, `version` VERSION, `dt` [s] and `rate_hz`, plus export's provenance
(source_bag, source_sha256, settings, settings_sha256, stats, software, ...).
"""
import json

import numpy as np

FORMAT = 'badgr-dataset'
VERSION = 1
MANIFEST_FORMAT = 'badgr-dataset-manifest'

#: name -> (dtype, shape after the step axis), in the order export writes them
STEP_ARRAYS = {
    'commands': (np.float32, (2,)),      # executed linear [m/s], angular [rad/s]
    'collision': (np.bool_, ()),
    'bumpy': (np.bool_, ()),
    'bumpiness': (np.float32, ()),       # the labeller's figure [rad/s] (NaN without samples)
    'position': (np.float64, (2,)),      # odometry x, y [m]
    'yaw': (np.float64, ()),             # [rad], in [-pi, pi)
    'gps': (np.float64, (3,)),           # lat, lon [deg], alt [m]; NaN without a fresh fix
    'heading': (np.float64, ()),         # compass [rad]; NaN when stale
    'stamp': (np.float64, ()),           # t_k [s]
    'image_stamp': (np.float64, ()),     # header stamp of the step's image [s]
    'step_index': (np.int32, ()),        # k on the bag's step grid (gaps show as jumps)
    'episode': (np.int32, ()),           # per file, from 0; an episode ends at a collision or a gap
    'done': (np.bool_, ()),              # last step of its episode
}
#: what training reads of each step (dataset.WindowDataset)
TRAINING_ARRAYS = ('commands', 'collision', 'bumpy', 'position', 'yaw', 'episode', 'done')


class SchemaError(ValueError):
    """A file that is not a dataset file of this format, or arrays that do not fit it."""


def empty_arrays():
    """The per-step arrays of a file with no step."""
    return {k: np.zeros((0,) + shape, dtype) for k, (dtype, shape) in STEP_ARRAYS.items()}


def check_arrays(arrays, images):
    """Raises SchemaError unless arrays has every STEP_ARRAYS key with its dtype and shape, all of one
    length, and images is uint8 [N, H, W, 3]."""
    missing = sorted(set(STEP_ARRAYS) - set(arrays))
    extra = sorted(set(arrays) - set(STEP_ARRAYS))
    if missing or extra:
        raise SchemaError('dataset arrays: missing %s, unknown %s' % (missing, extra))
    n = len(images)
    if images.dtype != np.uint8 or images.ndim != 4 or images.shape[3] != 3:
        raise SchemaError('dataset images must be uint8 [N, H, W, 3], got %s %s'
                          % (images.dtype, images.shape))
    for k, (dtype, shape) in STEP_ARRAYS.items():
        a = arrays[k]
        if a.dtype != dtype or a.shape != (n,) + shape:
            raise SchemaError('dataset array %s must be %s %s, got %s %s'
                              % (k, np.dtype(dtype).name, (n,) + shape, a.dtype.name, a.shape))


def write(f, images, arrays, attrs, compression=None):
    """Writes one dataset into the open h5py file f: images (chunked per image, compressed with
    `compression`), every per-step array, `format`, `version` and the given attributes (which must hold
    `dt` and `rate_hz`). No object times, so the same content gives the same bytes."""
    check_arrays(arrays, images)
    if 'dt' not in attrs or 'rate_hz' not in attrs:
        raise SchemaError('dataset attributes need dt and rate_hz')
    n, h, w = images.shape[:3]
    f.create_dataset('image', data=images, chunks=(1, h, w, 3) if n else None,
                     compression=compression if n else None, track_times=False)
    for k in STEP_ARRAYS:
        f.create_dataset(k, data=arrays[k], track_times=False)
    f.attrs['format'] = FORMAT
    f.attrs['version'] = VERSION
    for k, v in attrs.items():
        f.attrs[k] = v


def generate_record(f):
    """The `generate` attribute of an open h5py dataset file, parsed: the spec of the run generate wrote it
    from (its `run`: world type and seed, camera, detector; the plan's sim settings), or None for a file
    exported from a bag."""
    raw = f.attrs.get('generate')
    return None if raw is None else json.loads(raw)


def check_file(f, path, keys=TRAINING_ARRAYS):
    """Raises SchemaError naming path unless the open h5py file f is a dataset file of this format and
    version with the image, stamp and `keys` arrays of one length."""
    fmt = f.attrs.get('format')
    if isinstance(fmt, bytes):
        fmt = fmt.decode()
    if fmt != FORMAT:
        raise SchemaError('%s: not a BADGR dataset file (format %r, expected %r)' % (path, fmt, FORMAT))
    version = int(f.attrs.get('version', -1))
    if version != VERSION:
        raise SchemaError('%s: dataset version %d, this software reads %d (export the bags again)'
                          % (path, version, VERSION))
    missing = [k for k in ('image', 'stamp') + tuple(keys) if k not in f]
    if missing:
        raise SchemaError('%s: dataset arrays missing: %s' % (path, ', '.join(missing)))
    n = f['stamp'].shape[0]
    short = [k for k in ('image',) + tuple(keys) if f[k].shape[0] != n]
    if short:
        raise SchemaError('%s: arrays %s do not have the %d steps of stamp' % (path, ', '.join(short), n))
