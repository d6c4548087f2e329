"""Hand-made dataset files for the dataset / model / training tests (and the training defaults' model and
action limits they use), and loading extension-less executables (nodes/, scripts/) as modules."""

import importlib.machinery
import importlib.util

import numpy as np

from badgr_learning import schema
from badgr_learning.profile import default_action_limits

# The action limits of the tests' windows: the default robot profile's (0.75..1.25 m/s, -1..1 rad/s).
LIMITS = dict(zip(('action_low', 'action_high'), default_action_limits()))


def default_model():
    """The model of the training defaults (96 x 128 images, H 8, the default robot's limits)."""
    from badgr_learning.model import BadgrModel
    from badgr_learning.train import load_config
    return BadgrModel.from_config(load_config())


def tiny_train_config(**kw):
    """Training overrides of a few-step CPU run on the synthetic dataset (conftest's data_dir): batch 4,
    holdout and checkpoint every 2 steps, one thread, half the bags held out."""
    c = {'steps': 4, 'batch_size': 4, 'eval_every': 2, 'checkpoint_every': 2, 'log_every': 1,
         'progress': False, 'threads': 1, 'holdout_fraction': 0.5}
    c.update(kw)
    return c


def load_executable(path, name):
    """The Python executable at ``path`` (no .py suffix) imported as module ``name``."""
    loader = importlib.machinery.SourceFileLoader(name, path)
    spec = importlib.util.spec_from_loader(name, loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def write_h5(path, episodes, dt=0.25, image_fill=None):
    """A hand-made dataset file. episodes: list of dicts with per-step lists 'collision', optional
    'bumpy', 'x', 'y', 'yaw', 'linear', 'angular'; the last step of each episode gets done = True."""
    import h5py
    cols = {k: [] for k in ('collision', 'bumpy', 'x', 'y', 'yaw', 'linear', 'angular', 'episode')}
    for e, ep in enumerate(episodes):
        n = len(ep['collision'])
        for k, default in (('bumpy', 0), ('x', None), ('y', 0.0), ('yaw', 0.0), ('linear', 1.0),
                           ('angular', 0.0)):
            v = ep.get(k)
            if v is None:
                v = list(np.arange(n) * 0.25) if k == 'x' else [default] * n
            cols[k] += list(v)
        cols['collision'] += list(ep['collision'])
        cols['episode'] += [e] * n
    n = len(cols['episode'])
    ep = np.asarray(cols['episode'])
    done = np.r_[ep[1:] != ep[:-1], True]
    img = np.zeros((n, 96, 128, 3), np.uint8)
    for i in range(n):
        img[i] = (i * 10) % 256 if image_fill is None else image_fill(i)
    stamp = np.arange(n) * dt
    arrays = {
        'commands': np.stack([cols['linear'], cols['angular']], 1).astype(np.float32),
        'collision': np.asarray(cols['collision'], bool), 'bumpy': np.asarray(cols['bumpy'], bool),
        'bumpiness': np.asarray(cols['bumpy'], np.float32),
        'position': np.stack([cols['x'], cols['y']], 1).astype(np.float64),
        'yaw': np.asarray(cols['yaw'], np.float64), 'gps': np.full((n, 3), np.nan),
        'heading': np.full(n, np.nan), 'stamp': stamp, 'image_stamp': stamp,
        'step_index': np.arange(n, dtype=np.int32), 'episode': ep.astype(np.int32), 'done': done}
    with h5py.File(path, 'w') as f:
        schema.write(f, img, arrays, {'dt': dt, 'rate_hz': 1.0 / dt})
    return path
