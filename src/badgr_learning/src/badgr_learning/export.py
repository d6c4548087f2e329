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

from badgr_learning import __version__, schema
from badgr_learning.bagio import (STATE_DRIVING, STATE_FLIPPED, STREAM_TYPES, BagError, decode_image,
                                  read_streams)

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
    # IMU "stuck" events (Collision.kind STUCK) labelled this much earlier, where the stall began: the
    # detector declares a stall only after stall_time_s (0.7 s) below the commanded speed, so 0.7 puts the
    # label where the robot stopped. 0: at the event [s]
    stuck_onset_s: float = 0.0
    topics: dict = dataclasses.field(default_factory=lambda: {
        'image': 'camera/image_raw', 'cmd_vel': 'cmd_vel', 'odometry': 'odometry/filtered',
        'gps': 'navsat/fix', 'heading': 'compass/heading', 'collision': 'events/collision',
        'bumpiness': 'events/bumpiness', 'status': 'collector/status'})
    required: list = dataclasses.field(default_factory=lambda: [
        'image', 'cmd_vel', 'odometry', 'collision', 'bumpiness'])
    compression: str = 'lzf'                   # HDF5 filter for images: lzf, gzip or none [-]
    # time_source header: streams without a header (Twist cmd_vel) are on record time; 'shift' moves them
    # by the measured header - record offset of the other streams, 'refuse' fails the bag if it is > 0.05 s
    headerless: str = 'shift'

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
        if not 0.0 <= self.stuck_onset_s <= 10.0:
            raise ValueError('stuck_onset_s must be in [0, 10] s, got %r' % self.stuck_onset_s)
        unknown = set(self.required) - set(self.topics)
        if unknown:
            raise ValueError('required streams without a topic: %s' % sorted(unknown))
        for s in ('image', 'cmd_vel', 'odometry'):
            if s not in self.required:
                raise ValueError('stream %r cannot be optional' % s)
        if self.compression not in ('lzf', 'gzip', 'none'):
            raise ValueError('compression must be lzf, gzip or none, got %r' % self.compression)
        if self.headerless not in ('shift', 'refuse'):
            raise ValueError("headerless must be 'shift' or 'refuse', got %r" % self.headerless)
        return self

    def to_dict(self):
        return dataclasses.asdict(self)

    def digest(self):
        d = self.to_dict()
        # Settings added later are left out at their defaults, so datasets exported before they existed
        # still match (and are skipped) when nothing changed.
        for k, v in LATER_DEFAULTS.items():
            if d.get(k) == v:
                d.pop(k)
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()

    @classmethod
    def from_dict(cls, d, source='settings'):
        """Settings from a (partial) mapping over the defaults; `topics:` is merged over the default topics.
        Any problem is one ValueError line naming the key."""
        if not isinstance(d, dict):
            raise ValueError('%s: expected a mapping of settings, got %s' % (source, type(d).__name__))
        fields = {f.name: f for f in dataclasses.fields(cls)}
        bad = sorted(set(d) - set(fields))
        if bad:
            raise ValueError('%s: unknown key%s %s (known: %s)' % (
                source, 's' if len(bad) > 1 else '', ', '.join(bad), ', '.join(sorted(fields))))
        merged = cls().to_dict()
        for k, v in d.items():
            default = merged[k]
            if k == 'topics':
                if not isinstance(v, dict):
                    raise ValueError('%s: topics must be a mapping stream: topic, got %r' % (source, v))
                for stream, topic in v.items():
                    if stream not in STREAM_TYPES:
                        raise ValueError('%s: topics: unknown stream %r (known: %s)'
                                         % (source, stream, ', '.join(sorted(STREAM_TYPES))))
                    if not isinstance(topic, str) or not topic.strip('/'):
                        raise ValueError('%s: topics/%s must be a topic name, got %r'
                                         % (source, stream, topic))
                merged['topics'] = dict(default, **v)
            elif k == 'required':
                if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
                    raise ValueError('%s: required must be a list of stream names, got %r' % (source, v))
                merged[k] = v
            elif isinstance(default, bool) or isinstance(default, str):
                if type(v) is not type(default):
                    raise ValueError('%s: %s must be a %s, got %r' % (source, k, type(default).__name__, v))
                merged[k] = v
            elif isinstance(default, int) and not isinstance(default, bool):
                if isinstance(v, bool) or not isinstance(v, int):
                    raise ValueError('%s: %s must be an integer, got %r' % (source, k, v))
                merged[k] = v
            else:  # float
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ValueError('%s: %s must be a number, got %r' % (source, k, v))
                merged[k] = float(v)
        try:
            return cls(**merged).validate()
        except ValueError as e:
            raise ValueError('%s: %s' % (source, e))


# Settings added after datasets were first exported, with their defaults (see ExportSettings.digest).
LATER_DEFAULTS = {'headerless': 'shift', 'stuck_onset_s': 0.0}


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


def collision_flags(coll_t, coll, stuck_onset_s):
    """Per collision message: 1 where it reports a collision, and also within stuck_onset_s before the first
    message of each run of "stuck" messages (coll columns: collision, flip, stuck)."""
    flags = coll[:, 0].copy()
    if stuck_onset_s > 0 and len(coll_t):
        stuck = coll[:, 2] > 0.5
        for i in np.nonzero(stuck & ~np.r_[False, stuck[:-1]])[0]:
            flags[(coll_t >= coll_t[i] - stuck_onset_s) & (coll_t < coll_t[i])] = 1.0
    return flags


def label_streams(s, settings):
    """Streams -> per-step label arrays (kept steps only) and counts of dropped steps by reason.

    Steps of 1 / rate_hz from the latest first sample to the earliest last sample of the required streams;
    each stream is turned into per-step values by its own function below, then steps are selected."""
    dt = 1.0 / settings.rate_hz
    t0, stats = _step_grid(s, settings, dt)
    if t0 is None:
        return None, stats
    n = len(t0)
    i_img, i_cmd, gap = _stale_inputs(s, t0, settings, stats)
    not_driving = _collector_not_driving(s, t0)
    not_forward = s.cmd[np.maximum(i_cmd, 0), 0] < settings.min_linear_mps
    commands = executed_commands(s.cmd_t, s.cmd, t0, i_cmd, dt, settings.min_linear_mps)
    no_events = np.zeros(n, bool)
    collision = _any_in_step(s.coll_t, collision_flags(s.coll_t, s.coll, settings.stuck_onset_s), t0, dt) \
        if len(s.coll_t) else no_events
    flip = _any_in_step(s.coll_t, s.coll[:, 1], t0, dt) if len(s.coll_t) else no_events
    bumpiness, bumpy = bumpiness_per_step(s.bump_t, s.bump, t0, dt, settings.bumpy_threshold_radps)
    x, y, yaw = _poses(s.odom_t, s.odom, t0)
    gps = _newest(s.gps_t, s.gps, 3, t0, settings.gps_max_age_s)
    heading = _newest(s.heading_t, s.heading, 1, t0, settings.gps_max_age_s)[:, 0]
    idx, episode = select_steps(gap, not_driving, not_forward, collision, flip, stats)
    if len(idx) == 0:
        return None, stats
    done = np.ones(len(idx), bool)
    done[:-1] = episode[1:] != episode[:-1]
    stats['episodes'] = int(episode.max() + 1)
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
        'step_index': idx.astype(np.int32),
        'episode': episode.astype(np.int32),
        'done': done,
    }
    return arrays, stats


def _step_grid(s, settings, dt):
    """(step start times t_k, stats with the grid size and zeroed counters); t_k None if no whole step."""
    req_t = {'image': s.image_t, 'cmd_vel': s.cmd_t, 'odometry': s.odom_t, 'collision': s.coll_t,
             'bumpiness': s.bump_t, 'gps': s.gps_t, 'heading': s.heading_t, 'status': s.status_t}
    starts = [req_t[k][0] for k in settings.required if len(req_t[k])]
    ends = [req_t[k][-1] for k in settings.required if len(req_t[k])]
    t_first, t_last = max(starts), min(ends)
    n = int(np.floor((t_last - t_first) / dt + 1e-9))  # whole steps only: [t_k, t_k + dt] inside the bag
    stats = {'grid_steps': max(n, 0), 'dropped_gap': 0, 'dropped_not_driving': 0, 'dropped_not_forward': 0,
             'dropped_in_collision': 0, 'collisions': 0, 'flips': 0, 'episodes': 0, 'steps': 0, 'bumpy': 0,
             'gap_image': 0, 'gap_odometry': 0, 'gap_cmd_vel': 0,
             'collision_messages': int((s.coll[:, 0] > 0.5).sum()) if len(s.coll_t) else 0}
    if n <= 0:
        return None, stats
    return t_first + np.arange(n) * dt, stats


def _stale_inputs(s, t0, settings, stats):
    """(newest image index, newest command index, gap per step): a step is a gap when its image, odometry
    (before or after t_k: interpolation across a hole is not a pose) or command is older than its limit.
    Counts the steps each stream made stale into stats (a step can count for several)."""
    i_img = _latest(s.image_t, t0)
    i_odo = _latest(s.odom_t, t0)
    i_cmd = _latest(s.cmd_t, t0)
    gap_img = (i_img < 0) | (t0 - s.image_t[np.maximum(i_img, 0)] > settings.image_gap_s)
    gap_odo = (i_odo < 0) | (t0 - s.odom_t[np.maximum(i_odo, 0)] > settings.odometry_gap_s)
    gap_cmd = (i_cmd < 0) | (t0 - s.cmd_t[np.maximum(i_cmd, 0)] > settings.cmd_gap_s)
    i_odo_next = np.minimum(i_odo + 1, len(s.odom_t) - 1)
    gap_odo |= (s.odom_t[i_odo_next] - t0 > settings.odometry_gap_s)
    stats['gap_image'], stats['gap_odometry'], stats['gap_cmd_vel'] = (
        int(gap_img.sum()), int(gap_odo.sum()), int(gap_cmd.sum()))
    return i_img, i_cmd, gap_img | gap_odo | gap_cmd


def _collector_not_driving(s, t0):
    """Per step: the collector's state in effect at t_k is not driving (or it was flipped); none if the bag
    has no collector status."""
    if not len(s.status_t):
        return np.zeros(len(t0), bool)
    i_st = _latest(s.status_t, t0)
    state = np.where(i_st >= 0, s.status[np.maximum(i_st, 0), 0], -1)
    return (state != STATE_DRIVING) | (state == STATE_FLIPPED)


def executed_commands(cmd_t, cmd, t0, i_cmd, dt, min_linear):
    """Executed command per step: the time-weighted mean over [t_k, t_k + dt), cut at the first command that
    does not drive forward (the reset manoeuvre after a collision starts inside the collision step)."""
    n = len(t0)
    commands = np.zeros((n, 2), np.float64)
    for j in range(n):
        a, b = t0[j], t0[j] + dt
        i = max(i_cmd[j], 0)
        acc = np.zeros(2)
        tot = 0.0
        cur_t = a
        while True:
            nxt = cmd_t[i + 1] if i + 1 < len(cmd_t) else np.inf
            seg_end = min(nxt, b)
            if cmd[i, 0] < min_linear and tot > 0.0:
                break
            acc += cmd[i] * (seg_end - cur_t)
            tot += seg_end - cur_t
            if nxt >= b:
                break
            cur_t = nxt
            i += 1
        commands[j] = acc / tot if tot > 0 else cmd[max(i_cmd[j], 0)]
    return commands


def bumpiness_per_step(bump_t, bump, t0, dt, threshold):
    """(figure, bumpy) per step: the mean bumpiness figure of the samples inside the step (the one in effect
    if none; NaN without samples); bumpy = figure > threshold, or the labeller's own flag if threshold < 0."""
    n = len(t0)
    if not len(bump_t):
        return np.full(n, np.nan), np.zeros(n, bool)
    lo = np.searchsorted(bump_t, t0, side='left')
    hi = np.searchsorted(bump_t, t0 + dt, side='left')
    c = np.concatenate([[0.0], np.cumsum(bump[:, 0])])
    cnt = hi - lo
    i_b = _latest(bump_t, t0)
    eff = np.where(i_b >= 0, bump[np.maximum(i_b, 0), 0], np.nan)
    bumpiness = np.where(cnt > 0, (c[hi] - c[lo]) / np.maximum(cnt, 1), eff)
    if threshold >= 0:
        return bumpiness, np.nan_to_num(bumpiness, nan=0.0) > threshold
    return bumpiness, _any_in_step(bump_t, bump[:, 1], t0, dt)


def _poses(odom_t, odom, t0):
    """(x, y, yaw) of odometry interpolated at t_k (yaw unwrapped first, wrapped to [-pi, pi))."""
    yaw_u = np.unwrap(odom[:, 2])
    x = np.interp(t0, odom_t, odom[:, 0])
    y = np.interp(t0, odom_t, odom[:, 1])
    yaw = np.interp(t0, odom_t, yaw_u)
    return x, y, (yaw + np.pi) % (2 * np.pi) - np.pi


def _newest(tt, vals, width, t0, max_age):
    """[n, width]: the newest sample at or before t_k, NaN if none or older than max_age."""
    out = np.full((len(t0), width), np.nan)
    if len(tt):
        i = _latest(tt, t0)
        ok = (i >= 0) & (t0 - tt[np.maximum(i, 0)] <= max_age)
        out[ok] = vals[i[ok]].reshape(-1, width)
    return out


def select_steps(gap, not_driving, not_forward, collision, flip, stats):
    """(kept step indices, episode of each kept step). A step is dropped for a gap, the collector not
    driving, a command not driving forward, or being the continuation of a collision an earlier step already
    recorded (first reason wins; counted in stats). An episode ends at a collision or a dropped step."""
    keep = []
    episode = []
    ep = -1
    prev_kept = -2
    for j in range(len(gap)):
        if gap[j]:
            stats['dropped_gap'] += 1
        elif not_driving[j]:
            stats['dropped_not_driving'] += 1
        elif not_forward[j]:
            stats['dropped_not_forward'] += 1
        elif collision[j] and j > 0 and collision[j - 1]:
            stats['dropped_in_collision'] += 1
        else:
            if prev_kept != j - 1 or collision[prev_kept]:
                ep += 1
            keep.append(j)
            episode.append(ep)
            prev_kept = j
            stats['collisions'] += int(collision[j])
            stats['flips'] += int(flip[j])
    return np.asarray(keep, np.int64), np.asarray(episode, np.int64)


def header_offsets(s):
    """{stream: median(header stamp - record time) [s]} of the streams whose messages have a header."""
    return {k: float(np.median(v)) for k, v in sorted(s.offsets.items()) if len(v)}


def apply_time_base(s, settings, name):
    """With time_source header, put the header-less streams (Twist cmd_vel, on record time) on the header
    clock: shifted by the measured offset (headerless: shift) or refused (headerless: refuse) when the
    header stamps are more than 0.05 s from record time. Streams on different clocks are refused.
    Returns the median header - record offset [s] (None without header streams)."""
    offs = header_offsets(s)
    if not offs:
        return None
    offset = float(np.median(list(offs.values())))
    if settings.time_source != 'header':
        return offset
    spread = max(offs.values()) - min(offs.values())
    if spread > 0.5:
        raise BagError('%s: header stamps are not on one clock (header - record time: %s): export with '
                       'time_source bag' % (name, ', '.join('%s %+.2f s' % kv for kv in offs.items())))
    for stream in sorted(s.headerless):
        if abs(offset) <= 0.05:
            continue
        if settings.headerless == 'refuse':
            raise BagError('%s: %s has no header stamps, and the header stamps run %+.2f s from record time: '
                           'its messages cannot be paired with the others (set headerless: shift to move '
                           'them by that offset, or time_source: bag)' % (name, stream, offset))
        if stream == 'cmd_vel':
            s.cmd_t = s.cmd_t + offset
    return offset


def export_bag(bag_path, out_path, settings, sha256=None):
    """Export one bag to out_path (written to a temporary name and renamed on success)."""
    import h5py
    import cv2
    cv2.setNumThreads(1)
    settings.validate()
    name = os.path.basename(bag_path)
    sha256 = sha256 or sha256_file(bag_path)
    s = read_streams(bag_path, settings.topics, settings.required, settings.time_source)
    offset = apply_time_base(s, settings, name)
    if settings.time_source == 'bag' and len(s.image_t) > 10:
        span_bag = s.image_bag_t[-1] - s.image_bag_t[0]
        span_hdr = s.image_header_t[-1] - s.image_header_t[0]
        if span_bag > 1.0 and abs(span_hdr / span_bag - 1.0) > 0.1:
            raise BagError('%s: image header stamps span %.1f s but record times %.1f s: the bag was '
                           'recorded on another clock (use_sim_time not set?); export with time_source '
                           'header' % (name, span_hdr, span_bag))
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
    tmp = os.path.join(os.path.dirname(out_path) or '.',
                       '.%s.tmp-%d' % (os.path.basename(out_path), os.getpid()))
    comp = None if settings.compression == 'none' else settings.compression
    try:
        # no object times (root group included), so the same bag and settings give the same bytes
        fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
        fcpl.set_obj_track_times(False)
        with h5py.File(h5py.h5f.create(tmp.encode(), h5py.h5f.ACC_TRUNC, fcpl=fcpl)) as f:
            schema.write(f, images, arrays, {
                'source_bag': name, 'source_sha256': sha256, 'source_duration_s': float(s.duration_s),
                'source_messages': int(s.message_count),
                'source_topics': json.dumps(s.topics, sort_keys=True),
                'image_encoding_in': s.image_type or '', 'rate_hz': settings.rate_hz,
                'dt': 1.0 / settings.rate_hz, 'settings': json.dumps(settings.to_dict(), sort_keys=True),
                'settings_sha256': settings.digest(), 'stats': json.dumps(stats, sort_keys=True),
                'software': 'badgr_learning %s' % __version__}, compression=comp)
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
            if f.attrs.get('format') != schema.FORMAT:
                continue
            files.append({'file': os.path.basename(p), 'source_bag': str(f.attrs['source_bag']),
                          'source_sha256': str(f.attrs['source_sha256']),
                          'settings_sha256': str(f.attrs['settings_sha256']),
                          'stats': json.loads(f.attrs['stats']), 'steps': int(f['stamp'].shape[0])})
    manifest = {'format': schema.MANIFEST_FORMAT, 'version': schema.VERSION,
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


def check_bag(bag_path, settings, profile=None):
    """What export would find in one bag, without writing: {'bag', 'duration_s', 'streams', 'problems'}.

    streams: {stream: {'topic', 'type', 'count', 'rate_hz', 'start', 'end', 'header_offset_s'}} (offset
    None for header-less messages). problems: every reason the bag would fail or label badly, all at once.
    """
    import struct
    import rosbag
    from badgr_learning import bagio
    name = os.path.basename(bag_path)
    out = {'bag': bag_path, 'duration_s': 0.0, 'streams': {}, 'problems': [], 'notes': []}
    try:
        bag = rosbag.Bag(bag_path, 'r', skip_index=True)
    except rosbag.ROSBagUnindexedException:
        out['problems'].append('bag is unindexed or its index is damaged; try `rosbag reindex %s`' % name)
        return out
    except Exception as e:
        out['problems'].append('cannot open bag: %s: %s' % (type(e).__name__, e))
        return out
    try:
        topic_info, counts, t_start, t_end = bagio._bag_summary(bag)
        out['duration_s'] = t_end - t_start
        resolved, problems = bagio.resolve_topics_all(topic_info, settings.topics, settings.required, counts)
        out['problems'] += problems
        for stream in settings.topics:
            if stream not in resolved and stream not in settings.required:
                out['notes'].append('optional %s (%s) not in the bag' % (stream, settings.topics[stream]))
        by_topic = {t: k for k, t in resolved.items()}
        rec = {k: [] for k in resolved}
        hdr = {k: [] for k in resolved}
        first_image = None
        try:
            for topic, data, pytype, tb in bagio._iter_messages(bag, list(by_topic)):
                k = by_topic[topic]
                rec[k].append(tb)
                if getattr(pytype, '_has_header', False) and len(data) >= 12:
                    h = struct.unpack_from('<3I', data, 0)
                    hdr[k].append(h[1] + 1e-9 * h[2])
                if k == 'image' and first_image is None:
                    first_image = (pytype, data)
        except Exception as e:
            out['problems'].append('corrupt or truncated bag: %s: %s' % (type(e).__name__, e))
    finally:
        bag.close()
    offsets = {}
    for k, t in resolved.items():
        r = np.sort(np.asarray(rec[k]))
        info = {'topic': t, 'type': topic_info[t], 'count': len(r), 'rate_hz': None, 'start': None,
                'end': None, 'header_offset_s': None}
        if len(r):
            info['start'], info['end'] = float(r[0] - t_start), float(r[-1] - t_start)
            if len(r) > 1 and r[-1] > r[0]:
                info['rate_hz'] = (len(r) - 1) / float(r[-1] - r[0])
        if len(hdr[k]) == len(rec[k]) and len(hdr[k]):
            info['header_offset_s'] = float(np.median(np.asarray(hdr[k]) - np.asarray(rec[k])))
            offsets[k] = info['header_offset_s']
        nominal = (profile or {}).get('rates_hz', {}).get(k)
        if nominal and info['rate_hz'] is not None and info['rate_hz'] < 0.5 * nominal:
            out['problems'].append('%s (%s) runs at %.1f Hz, below half the profile\'s %.1f Hz'
                                   % (k, t, info['rate_hz'], nominal))
        out['streams'][k] = info
    if first_image is not None:
        why = bagio.image_encoding_problem(*first_image)
        if why:
            out['problems'].append('%s: %s' % (resolved['image'], why))
    if offsets:
        spread = max(offsets.values()) - min(offsets.values())
        off = float(np.median(list(offsets.values())))
        headerless = [k for k in resolved if k not in offsets]
        if settings.time_source == 'header':
            if spread > 0.5:
                per = ', '.join('%s %+.2f s' % kv for kv in sorted(offsets.items()))
                out['problems'].append('header stamps are not on one clock (header - record time: %s): use '
                                       'time_source bag' % per)
            elif abs(off) > 0.05:
                for k in headerless:
                    if settings.headerless == 'refuse':
                        out['problems'].append('%s has no header stamps and the header clock runs %+.2f s '
                                               'from record time (headerless: refuse)' % (k, off))
                    else:
                        out['notes'].append('%s has no header stamps: shifted by the measured offset %+.2f s'
                                            % (k, off))
        elif 'image' in offsets and len(rec['image']) > 10:
            r, h = np.asarray(rec['image']), np.asarray(hdr['image'])
            span_bag, span_hdr = r.max() - r.min(), h.max() - h.min()
            if span_bag > 1.0 and abs(span_hdr / span_bag - 1.0) > 0.1:
                out['problems'].append('image header stamps span %.1f s but record times %.1f s: recorded on '
                                       'another clock; use time_source header' % (span_hdr, span_bag))
    return out


def format_check(res):
    """Human-readable report of check_bag()."""
    name = os.path.basename(res['bag'])
    lines = ['%s: %.1f s of record time' % (name, res['duration_s'])]
    for k, i in sorted(res['streams'].items()):
        rate = '%7.1f Hz' % i['rate_hz'] if i['rate_hz'] is not None else '      - Hz'
        span = ('%8.2f .. %8.2f s' % (i['start'], i['end'])) if i['start'] is not None else '   no messages'
        off = 'no header'
        if i['header_offset_s'] is not None:
            off = 'header-record %+.3f s' % i['header_offset_s']
        lines.append('  %-9s %-32s %-28s %7d msgs %s  %s  %s'
                     % (k, i['topic'], i['type'], i['count'], rate, span, off))
    for n in res['notes']:
        lines.append('  note: %s' % n)
    if res['problems']:
        lines.append('  %d problem%s:' % (len(res['problems']), 's' if len(res['problems']) > 1 else ''))
        lines += ['    - %s' % p for p in res['problems']]
    else:
        lines.append('  ok')
    return '\n'.join(lines)


def low_yield_warning(name, stats, min_fraction=0.01):
    """A warning line when under min_fraction of the grid steps are usable, or when the collision detector
    fired but no kept step holds a collision; None otherwise. The reasons are counted."""
    grid, steps = stats.get('grid_steps', 0), stats.get('steps', 0)
    msgs = []
    if grid > 0 and steps < min_fraction * grid:
        reasons = []
        for key, what in (('dropped_gap', 'an input too old'),
                          ('dropped_not_driving', 'collector not DRIVING'),
                          ('dropped_not_forward', 'command not forward'),
                          ('dropped_in_collision', 'still in a collision')):
            if stats.get(key):
                reasons.append('%d %s' % (stats[key], what))
        if stats.get('dropped_gap'):
            reasons.append('stale per stream: image %d, odometry %d, cmd_vel %d' % (
                stats.get('gap_image', 0), stats.get('gap_odometry', 0), stats.get('gap_cmd_vel', 0)))
        msgs.append('%d usable step%s of %d (%.2f %%): %s' % (steps, '' if steps == 1 else 's', grid,
                                                              100.0 * steps / grid, '; '.join(reasons)))
    if stats.get('collision_messages', 0) > 0 and steps > 0 and stats.get('collisions', 0) == 0:
        msgs.append('the collision detector fired in %d messages but no usable step holds a collision '
                    '(%d dropped still in a collision, %d not driving)' % (
                        stats['collision_messages'], stats.get('dropped_in_collision', 0),
                        stats.get('dropped_not_driving', 0)))
    return ('WARNING: %s: %s' % (name, '; '.join(msgs))) if msgs else None


def load_settings(path, robot=None):
    """ExportSettings from the defaults, the robot profile's topics, then a settings YAML (partial; its
    topics: merged over). Raises ValueError with one line naming the file and key."""
    import yaml
    from badgr_learning.profile import export_topics, load_profile
    base = {}
    profile = None
    if robot:
        profile = load_profile(robot)
        base['topics'] = export_topics(profile)
    d = {}
    if path:
        try:
            with open(path) as f:
                d = yaml.safe_load(f) or {}
        except OSError as e:
            raise ValueError('settings %s: %s' % (path, e.strerror))
        except yaml.YAMLError as e:
            raise ValueError('settings %s: not valid YAML: %s' % (path, ' '.join(str(e).split())))
        if not isinstance(d, dict):
            raise ValueError('settings %s: expected a mapping of settings, got %s' % (path, type(d).__name__))
    merged = dict(base)
    for k, v in d.items():
        if k == 'topics' and isinstance(v, dict) and 'topics' in merged:
            merged['topics'] = dict(merged['topics'], **v)
        else:
            merged[k] = v
    return ExportSettings.from_dict(merged, source='settings %s' % path if path else 'settings'), profile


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
