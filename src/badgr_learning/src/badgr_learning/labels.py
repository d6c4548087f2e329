"""Labels of one bag's streams (Algorithm 1, lines 11-13 of the BADGR paper) and the time base they are on.

Step k covers [t_k, t_k + dt) with t_k = t_0 + k dt, t_0 the first time every required stream has a
message. Per step: the newest image at or before t_k; the command executed over the step (time-weighted
mean of cmd_vel, up to the first command that is not forward); collision = a collision event true in
effect at t_k or received within the step; bumpiness = mean detector figure over the step, bumpy = a bumpy
flag in the step (or figure > bumpy_threshold_radps when that is set, for relabelling); pose from
odometry/filtered interpolated at t_k; newest GPS fix and compass heading. Steps are dropped (and
episodes broken) when the collector is not DRIVING at t_k, the command at t_k does not drive forward
(reverse, stop, in-place turn), an input is older than its gap limit, or the robot is still in the
collision the previous step ended with. A collision step is the last of its episode.

The time base: the clock rules (`clock_rules`) that decide whether a bag's header stamps and record
times can be paired, written once for export (`apply_time_base`) and `export --check` alike.
"""

import numpy as np

from badgr_learning.bagio import BagError
from badgr_learning.collector.state_machine import State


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
    return (state != State.DRIVING) | (state == State.FLIPPED)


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


# --- time base: the clock rules --------------------------------------------------------------------------
# Header stamps of different streams this far apart (header - record time, per stream) are not one clock.
ONE_CLOCK_SPREAD_S = 0.5
# A header clock further than this from record time leaves the header-less streams (Twist cmd_vel, on
# record time) unpaired with the others: they are shifted by the offset, or the bag refused.
HEADERLESS_OFFSET_S = 0.05
# With time_source bag: image header stamps whose span differs from the record times' span by more than
# this fraction were stamped on another clock (use_sim_time not set) ...
OTHER_CLOCK_SPAN_RATIO = 0.1
# ... judged only over more images than this and more record time than this [s].
OTHER_CLOCK_MIN_IMAGES = 10
OTHER_CLOCK_MIN_SPAN_S = 1.0


def clock_rules(offsets, headerless, image_record_t, image_header_t, settings):
    """(offset, problems, shifted): the clock rules on one bag's measured stamps.

    offsets: {stream: median(header stamp - record time) [s]} of the streams with header stamps;
    headerless: streams whose messages have no header; image_record_t, image_header_t: each image's record
    time and header stamp [s]. offset: the median of the offsets (None without header streams); problems:
    every reason the bag's clocks cannot be used with these settings (export fails on the first);
    shifted: the header-less streams to move by offset (time_source header, headerless shift)."""
    problems, shifted = [], []
    offset = float(np.median(list(offsets.values()))) if offsets else None
    if settings.time_source == 'bag':
        why = _other_clock(np.asarray(image_record_t, np.float64), np.asarray(image_header_t, np.float64))
        if why:
            problems.append(why)
    elif offsets:
        spread = max(offsets.values()) - min(offsets.values())
        if spread > ONE_CLOCK_SPREAD_S:
            per = ', '.join('%s %+.2f s' % kv for kv in sorted(offsets.items()))
            problems.append('header stamps are not on one clock (header - record time: %s): export with '
                            'time_source bag' % per)
        elif abs(offset) > HEADERLESS_OFFSET_S:
            for stream in sorted(headerless):
                if settings.headerless == 'refuse':
                    problems.append('%s has no header stamps, and the header stamps run %+.2f s from '
                                    'record time: its messages cannot be paired with the others (set '
                                    'headerless: shift to move them by that offset, or time_source: bag)'
                                    % (stream, offset))
                else:
                    shifted.append(stream)
    return offset, problems, shifted


def _other_clock(record_t, header_t):
    """None, or why the image header stamps say the bag was recorded on another clock than record time."""
    if len(record_t) <= OTHER_CLOCK_MIN_IMAGES:
        return None
    order = np.argsort(record_t, kind='stable')
    span_bag = record_t[order[-1]] - record_t[order[0]]
    span_hdr = header_t[order[-1]] - header_t[order[0]]
    if span_bag > OTHER_CLOCK_MIN_SPAN_S and abs(span_hdr / span_bag - 1.0) > OTHER_CLOCK_SPAN_RATIO:
        return ('image header stamps span %.1f s but record times %.1f s: the bag was recorded on another '
                'clock (use_sim_time not set?); export with time_source header' % (span_hdr, span_bag))
    return None


def header_offsets(s):
    """{stream: median(header stamp - record time) [s]} of the streams whose messages have a header."""
    return {k: float(np.median(v)) for k, v in sorted(s.offsets.items()) if len(v)}


def apply_time_base(s, settings, name):
    """Put the streams on one time base by the clock rules: with time_source header the header-less
    streams (Twist cmd_vel, on record time) are shifted by the measured offset (headerless: shift); a bag
    the rules refuse raises BagError. Returns the median header - record offset [s] (None without header
    streams)."""
    offset, problems, shifted = clock_rules(header_offsets(s), s.headerless, s.image_bag_t, s.image_header_t,
                                            settings)
    if problems:
        raise BagError('%s: %s' % (name, problems[0]))
    if 'cmd_vel' in shifted:
        s.cmd_t = s.cmd_t + offset
    return offset
