"""Horizon windows cut at load time from the exported HDF5 files, the 50/50 samplers, bag splits.

A window starts at any stored step t of an episode and covers actions t..t+H-1. Output h (0-based) is the
state after executing actions 0..h, so its labels are: collision_h / bumpy_h = the labels of step t+h
(what happened while action t+h ran), position_h = pose of step t+h+1 in the frame of step t.
`done_h` = step t+h is past the episode's last step. After done:
- actions are uniform random in the action limits (as the original code did), so the model learns that
  after a collision nothing it does matters;
- if the episode ended in a collision the collision label stays on (sticky) and is trained on;
  otherwise (reset, gap, end of bag) it is masked;
- bumpy and position are masked.
"""

import fnmatch
import glob
import os

import numpy as np
import torch
from torch.utils.data import Dataset, Sampler

from badgr_learning import schema

PER_STEP_KEYS = schema.TRAINING_ARRAYS


def dataset_files(data_dir):
    """The dataset files of data_dir that hold at least one step (export writes empty ones for bags
    without a usable step, so that they are skipped next time)."""
    import h5py
    files = sorted(glob.glob(os.path.join(data_dir, '*.h5')))
    if not files:
        raise FileNotFoundError('no dataset files (*.h5) in %s' % data_dir)
    keep = []
    for f in files:
        try:
            h = h5py.File(f, 'r')
        except OSError as e:
            raise schema.SchemaError('%s: not an HDF5 file (%s)' % (f, e))
        with h:
            schema.check_file(h, f)
            if h['stamp'].shape[0] > 0:
                keep.append(f)
    if not keep:
        raise ValueError('every dataset file in %s is empty' % data_dir)
    return keep


def holdout_patterns(holdout_bags):
    """The stems (or shell patterns of stems) that `holdout_bags` names: paths and extensions dropped."""
    return [os.path.splitext(os.path.basename(b))[0] for b in holdout_bags]


def is_holdout(stem, patterns):
    """True if a file or bag stem matches one of `holdout_patterns` (exactly or as a shell pattern)."""
    return any(fnmatch.fnmatchcase(stem, w) for w in patterns)


def split_by_bag(files, holdout_fraction=0.1, holdout_bags=(), seed=0):
    """(train_files, holdout_files). Named holdout bags win over the fraction: file or bag stems, or shell
    patterns of them (`urban_s6_*`: every split of world urban_s6 whatever its date); each must match.

    With fraction > 0 and at least 2 files, at least one file is held out; a single file is all train.
    """
    files = sorted(files)
    stems = {f: os.path.splitext(os.path.basename(f))[0] for f in files}
    if holdout_bags:
        want = holdout_patterns(holdout_bags)
        missing = [w for w in want if not fnmatch.filter(stems.values(), w)]
        if missing:
            raise ValueError('holdout bags not in the dataset: %s' % sorted(missing))
        hold = [f for f in files if is_holdout(stems[f], want)]
    elif holdout_fraction > 0 and len(files) >= 2:
        k = max(1, int(round(holdout_fraction * len(files))))
        k = min(k, len(files) - 1)
        order = np.random.default_rng(seed).permutation(len(files))
        hold = sorted(files[i] for i in order[:k])
    else:
        hold = []
    train = [f for f in files if f not in hold]
    return train, hold


def mirror(image, window):
    """The window of the robot's mirror image (left <-> right): the camera image flipped about its vertical
    axis, the yaw rates and the lateral positions negated; labels, speeds and masks unchanged. Valid for a
    robot and camera symmetric about the robot's x axis (the Jackal, the camera on that axis), where the
    mirrored world is as plausible as the real one: turning into an obstacle on the left is the mirror of
    turning into one on the right."""
    w = dict(window)
    a = window['actions'].copy()
    a[:, 1] = -a[:, 1]
    p = window['position'].copy()
    p[:, 1] = -p[:, 1]
    w['actions'], w['position'] = a, p
    return image[:, ::-1], w


def _image_shapes(files):
    """(images, height, width, channels) of each file's image dataset, from the HDF5 metadata alone."""
    import h5py
    shapes = []
    for path in files:
        with h5py.File(path, 'r') as f:
            shapes.append(tuple(f['image'].shape))
    return shapes


def _image_array(files):
    shapes = _image_shapes(files)
    if not shapes:
        return np.zeros((0, 1, 1, 3), np.uint8)
    if len({s[1:] for s in shapes}) > 1:
        raise ValueError('dataset files of several image sizes: %s' % sorted({s[1:] for s in shapes}))
    return np.empty((sum(s[0] for s in shapes),) + shapes[0][1:], np.uint8)


def image_bytes(files):
    """Bytes the files' images take uncompressed: what preload_images holds in memory for them."""
    return sum(int(np.prod(s)) for s in _image_shapes(files))


def memory_available():
    """MemAvailable of /proc/meminfo [bytes]; None where the system has no such file."""
    try:
        with open('/proc/meminfo') as f:
            for line in f:
                if line.startswith('MemAvailable:'):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def open_file_budget(n_files, reserve=256):
    """How many dataset files one process may hold open to read images from (preload_images false): all of
    them where the open-files limit allows, raising the soft limit towards the hard one if need be (the
    common default soft limit, 1024, is under the general model's ~1000 files plus the process's own);
    else what the limit leaves after `reserve` for everything else, at least 16 (then the least recently
    drawn file is closed to open another)."""
    try:
        import resource
    except ImportError:        # not a POSIX system: no limit to read
        return max(1, n_files)
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    want = n_files + reserve
    if soft != resource.RLIM_INFINITY and soft < want:
        new = want if hard == resource.RLIM_INFINITY else min(want, hard)
        try:
            resource.setrlimit(resource.RLIMIT_NOFILE, (new, hard))
            soft = new
        except (ValueError, OSError):
            pass
    if soft == resource.RLIM_INFINITY:
        return max(1, n_files)
    return max(1, min(n_files, max(16, soft - reserve)))


PRELOAD_FRACTION = 0.8   # preloading may take at most this share of the memory available


def check_preload(files, processes=1, available=None):
    """ValueError when preload_images would hold the files' images (x processes training side by side) in
    more than PRELOAD_FRACTION of the memory available: a clear refusal instead of the OOM killer."""
    avail = memory_available() if available is None else available
    if avail is None:
        return
    need = image_bytes(files) * processes
    if need > PRELOAD_FRACTION * avail:
        times = ' x %d processes' % processes if processes > 1 else ''
        raise ValueError('preload_images: the images of %d files take %s uncompressed%s, more than %d %% of '
                         'the %s of memory available: set preload_images: false (each image is then read '
                         'from its file when drawn)' % (len(files), _size(need / processes), times,
                                                        round(100 * PRELOAD_FRACTION), _size(avail)))


def _size(n_bytes):
    return '%.1f GB' % (n_bytes / 1e9) if n_bytes >= 1e9 else '%.1f MB' % (n_bytes / 1e6)


class WindowDataset(Dataset):
    """H-step windows over a set of dataset files.

    Items are dicts of tensors: image uint8 [height, width, 3] (as stored), actions float32 [H,2] (m/s,
    rad/s), collision, collision_mask, bumpy, bumpy_mask, done float32 [H], position float32 [H,2] (m, start
    frame), position_mask float32 [H]. horizon and the action limits (low, high: linear [m/s], angular
    [rad/s], which bound the random actions after done) are the model's: train passes its config's.
    """

    def __init__(self, files, horizon, action_low, action_high, preload_images=True, mirror_prob=0.0):
        import h5py
        self.files = list(files)
        self.horizon = int(horizon)
        self.low = np.asarray(action_low, np.float32)
        self.high = np.asarray(action_high, np.float32)
        self.mirror_prob = float(mirror_prob)
        if not 0.0 <= self.mirror_prob <= 1.0:
            raise ValueError('mirror_prob must be in [0, 1], got %r' % mirror_prob)
        if self.mirror_prob and not np.isclose(self.low[1], -self.high[1]):
            raise ValueError('mirror_prob needs an angular range symmetric about 0 (got [%g, %g] rad/s): '
                             'a mirrored window negates the yaw rate' % (self.low[1], self.high[1]))
        self.preload = preload_images
        self._h5 = {}     # file index -> open handle, least recently drawn first
        self._max_open = open_file_budget(len(self.files)) if not preload_images else 0
        cols = {k: [] for k in PER_STEP_KEYS}
        # preloaded images go straight into one array (no second copy while joining the files' arrays)
        self.images = _image_array(self.files) if preload_images else None
        file_of, local = [], []
        ep_offset = at = 0
        for fi, path in enumerate(self.files):
            with h5py.File(path, 'r') as f:
                n = f['stamp'].shape[0]
                for k in PER_STEP_KEYS:
                    v = f[k][:]
                    if k == 'episode':
                        v = v.astype(np.int64) + ep_offset
                    cols[k].append(v)
                ep_offset = int(cols['episode'][-1].max()) + 1 if n else ep_offset
                if f['image'].shape[0] != n:
                    raise ValueError('%s: %d images for %d steps'
                                     % (os.path.basename(path), f['image'].shape[0], n))
                if preload_images and n:
                    f['image'].read_direct(self.images, np.s_[0:n], np.s_[at:at + n])
                at += n
                file_of.append(np.full(n, fi, np.int32))
                local.append(np.arange(n, dtype=np.int64))
        if not file_of or not sum(len(x) for x in file_of):
            raise ValueError('no steps in the dataset files %s' % [os.path.basename(f) for f in self.files])
        for k in PER_STEP_KEYS:
            setattr(self, k, np.concatenate(cols[k]))
        self.file_of = np.concatenate(file_of)
        self.local = np.concatenate(local)
        n = len(self.episode)
        # last global index of each step's episode (episodes are contiguous within a file)
        self.ep_last = np.empty(n, np.int64)
        ends = np.nonzero(np.r_[self.episode[1:] != self.episode[:-1], True])[0]
        starts = np.r_[0, ends[:-1] + 1]
        for s, e in zip(starts, ends):
            self.ep_last[s:e + 1] = e
        self.ep_collided = self.collision[self.ep_last].astype(bool)
        # window t contains a collision label (in the horizon or sticky after done)
        h = self.horizon
        self.has_collision = np.zeros(n, bool)
        for t in range(n):
            last = self.ep_last[t]
            self.has_collision[t] = bool(self.collision[t:min(t + h, last + 1)].any()) or \
                (self.ep_collided[t] and t + h - 1 > last)
        # window t is bumpy at every one of its H steps, all inside its episode (the original code's
        # rebalance key for the bumpy model: all-bumpy horizons against the rest)
        bumpy = self.bumpy.astype(bool)
        run = np.zeros(n + 1, np.int64)   # run[t]: consecutive bumpy steps from t on, within t's episode
        for t in range(n - 1, -1, -1):
            run[t] = (run[t + 1] + 1 if t + 1 <= self.ep_last[t] else 1) if bumpy[t] else 0
        self.all_bumpy = run[:n] >= h

    def __len__(self):
        return len(self.episode)

    def _image(self, i):
        if self.preload:
            return self.images[i]
        fi = int(self.file_of[i])
        f = self._h5.pop(fi, None)
        if f is None:  # opened lazily per process (h5py handles do not survive fork)
            import h5py
            if len(self._h5) >= self._max_open:      # the least recently drawn file makes room
                self._h5.pop(next(iter(self._h5))).close()
            f = h5py.File(self.files[fi], 'r')
        self._h5[fi] = f                             # most recently drawn last
        return f['image'][int(self.local[i])]

    def window(self, t, rand_actions=None):
        """Arrays of window t. rand_actions [H,2] in [0,1) fills the actions after done."""
        h = self.horizon
        last = int(self.ep_last[t])
        steps = t + np.arange(h)
        inside = steps <= last
        done = ~inside
        si = np.minimum(steps, last)
        if rand_actions is None:
            rand_actions = np.random.random_sample((h, 2))
        rand = self.low + (self.high - self.low) * np.asarray(rand_actions, np.float32)
        actions = np.where(inside[:, None], self.commands[si], rand).astype(np.float32)
        collided = bool(self.ep_collided[t])
        collision = np.where(inside, self.collision[si], collided).astype(np.float32)
        # sticky within the horizon too: a collision at step t+c stays on for h > c
        collision = np.maximum.accumulate(collision)
        collision_mask = (inside | collided).astype(np.float32)
        bumpy = np.where(inside, self.bumpy[si], False).astype(np.float32)
        bumpy_mask = inside.astype(np.float32)
        nxt = steps + 1
        pos_ok = nxt <= last
        ni = np.minimum(nxt, last)
        c, s = np.cos(self.yaw[t]), np.sin(self.yaw[t])
        d = self.position[ni] - self.position[t]
        pos = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
        pos = np.where(pos_ok[:, None], pos, 0.0).astype(np.float32)
        return {'actions': actions, 'collision': collision, 'collision_mask': collision_mask,
                'bumpy': bumpy, 'bumpy_mask': bumpy_mask, 'position': pos,
                'position_mask': pos_ok.astype(np.float32), 'done': done.astype(np.float32)}

    def __getitem__(self, t):
        # t: a step index, or (index, stream) from HeadBalancedSampler: a collision-stream window trains
        # collision and position only, a bumpy-stream window bumpy only (the original code's two networks,
        # each on its own rebalanced draws)
        stream = None
        if isinstance(t, (tuple, list)):
            t, stream = t
        t = int(t)
        # torch's RNG: seeded by the training seed, distinct per DataLoader worker
        w = self.window(t, torch.rand(self.horizon, 2, dtype=torch.float64).numpy())
        if stream == BUMPY_STREAM:
            w['collision_mask'] = np.zeros_like(w['collision_mask'])
            w['position_mask'] = np.zeros_like(w['position_mask'])
        elif stream == COLLISION_STREAM:
            w['bumpy_mask'] = np.zeros_like(w['bumpy_mask'])
        elif stream is not None:
            raise ValueError('unknown sampling stream %r' % (stream,))
        image = self._image(t)
        if self.mirror_prob and float(torch.rand(1)) < self.mirror_prob:
            image, w = mirror(image, w)
        out = {k: torch.from_numpy(v) for k, v in w.items()}
        out['image'] = torch.from_numpy(np.ascontiguousarray(image))
        return out


COLLISION_STREAM, BUMPY_STREAM = 0, 1


def _draw(rng, pos, neg, n, frac):
    """n indices, each from pos with probability frac (else from neg), with replacement; one class empty:
    all from the other."""
    if len(pos) == 0:
        frac = 0.0
    elif len(neg) == 0:
        frac = 1.0
    take_pos = rng.random(n) < frac
    out = np.empty(n, np.int64)
    npos = int(take_pos.sum())
    if npos:
        out[take_pos] = pos[rng.integers(0, len(pos), npos)]
    if n - npos:
        out[~take_pos] = neg[rng.integers(0, len(neg), n - npos)]
    return out


class BalancedCollisionSampler(Sampler):
    """Draws windows with and without a collision label 50/50 (with replacement), as the original code.

    With DDP, each rank draws its own num_samples from a generator seeded by (seed, epoch, rank).
    If one class is empty, draws come from the other.
    """

    def __init__(self, has_collision, num_samples, seed=0, rank=0, positive_fraction=0.5):
        self.pos = np.nonzero(np.asarray(has_collision))[0]
        self.neg = np.nonzero(~np.asarray(has_collision, bool))[0]
        if len(self.pos) + len(self.neg) == 0:
            raise ValueError('empty dataset')
        self.num_samples = int(num_samples)
        self.seed, self.rank, self.epoch = int(seed), int(rank), 0
        self.positive_fraction = positive_fraction
        self.start = 0

    def set_epoch(self, epoch, start=0):
        """Draws of `epoch`, from draw `start` on (a resumed run continues mid-epoch)."""
        self.epoch = int(epoch)
        self.start = int(start)

    def __len__(self):
        return self.num_samples - self.start

    def __iter__(self):
        rng = np.random.default_rng([self.seed, self.epoch, self.rank])
        out = _draw(rng, self.pos, self.neg, self.num_samples, self.positive_fraction)
        return iter(out[self.start:].tolist())


class HeadBalancedSampler(BalancedCollisionSampler):
    """The original code's balancing in one multi-head network: it trained a collision (and position)
    network on 50/50 draws of windows with / without a collision and a bumpy network on 50/50 draws of
    all-bumpy windows / the rest. Here each draw belongs to one of two streams (bumpy_fraction of them to
    the bumpy one): the collision stream draws 50/50 on the collision label (or uniformly when `has_collision`
    is all False, balance_collision off) and trains collision and position; the bumpy stream draws 50/50
    on `all_bumpy` and trains bumpy alone (WindowDataset masks the other heads). Yields (index, stream).
    Seeding, epochs and resuming as BalancedCollisionSampler."""

    def __init__(self, has_collision, all_bumpy, num_samples, seed=0, rank=0, bumpy_fraction=0.5):
        super().__init__(has_collision, num_samples, seed=seed, rank=rank)
        all_bumpy = np.asarray(all_bumpy, bool)
        if len(all_bumpy) != len(self.pos) + len(self.neg):
            raise ValueError('all_bumpy has %d windows, has_collision %d'
                             % (len(all_bumpy), len(self.pos) + len(self.neg)))
        if not 0.0 < bumpy_fraction < 1.0:
            raise ValueError('bumpy_fraction must be in (0, 1), got %r' % bumpy_fraction)
        self.bpos, self.bneg = np.nonzero(all_bumpy)[0], np.nonzero(~all_bumpy)[0]
        self.bumpy_fraction = float(bumpy_fraction)

    def __iter__(self):
        rng = np.random.default_rng([self.seed, self.epoch, self.rank, 1])
        n = self.num_samples
        stream = (rng.random(n) < self.bumpy_fraction).astype(np.int64)   # 1: BUMPY_STREAM
        bumpy = stream == BUMPY_STREAM
        idx = np.empty(n, np.int64)   # each stream draws only its own share
        idx[bumpy] = _draw(rng, self.bpos, self.bneg, int(bumpy.sum()), 0.5)
        idx[~bumpy] = _draw(rng, self.pos, self.neg, int((~bumpy).sum()), self.positive_fraction)
        return iter(list(zip(idx[self.start:].tolist(), stream[self.start:].tolist())))
