"""The IMU collision detector's stuck labels against the simulator's ground truth, on a generate world run
(`rosrun badgr_learning detector_truth`): a label check, never part of a dataset.

A run is driven exactly as `generate` drives it (WorldRun: collector, detectors, resets) with the
simulator's ground truth on and no frames rendered. While the collector is DRIVING forward (command >=
min_cmd_speed_mps) it measures:

- pinned_s: time in stretches of at least `PINNED_MIN_S` where the body's true planar speed stays below
  `PINNED_SPEED_MPS`: the robot held by an obstacle or thick grass while it is commanded to drive, which the
  detector missed (the collector would have reset);
- the quiet rule's onsets while DRIVING, split by the true speed over the `MOVING_LOOKBACK_S` before each:
  above `MOVING_SPEED_MPS` the robot was moving (a false stuck), else it had stopped;
- the collision onsets while DRIVING by kind (impact, stuck, flip);
- the mean |w| over 1-s windows (every 0.1 s) while pinned and while moving (true speed above
  `MOVING_SPEED_MPS`), and the share of moving windows below the detector's quiet_gyro_radps;
- thick grass: each entry of the body's centre into thick grass while DRIVING, and how it ended: the first
  collision onset before the robot left the patch (by kind), or crossed (out of the patch, or out of DRIVING,
  with none). For the stuck ones, the time and distance from the entry to the label: a model with a
  horizon of H steps sees "stuck" in the frames at the patch's edge only where the label comes within H
  steps of the entry.
"""
import numpy as np

from badgr_learning.collector.state_machine import State

PINNED_SPEED_MPS = 0.05
PINNED_MIN_S = 2.0
MOVING_SPEED_MPS = 0.2
MOVING_LOOKBACK_S = 0.3
GYRO_WINDOW_S = 1.0
KINDS = {2: 'impact', 3: 'stuck', 4: 'flip'}
THICK_GAP_S = 0.5     # a patch left for less than this (the centre on its edge) is still the same entry


class _Recorder:
    """What one run produced, as lists the metrics read."""

    def __init__(self):
        self.gt = []      # (stamp, true planar speed [m/s], terrain class)
        self.imu = []     # (stamp, |w|)
        self.pub = []     # (stamp, collision, kind, stuck_quiet, collector state)
        self.ticks = []   # (t, collector state after the tick, commanded linear speed)
        self.machine = None


def _detectors(detector, profile, config, rec):
    from badgr_learning.generate.detectors import RunDetectors

    class Recording(RunDetectors):
        def imu_sample(self, t, accel, gyro):
            rec.imu.append((t, float(np.linalg.norm(gyro))))
            for r in self.imu.add_imu(t, accel, gyro):
                rec.pub.append((r.stamp_s, bool(r.collision), int(r.kind), bool(r.stuck_quiet),
                                int(rec.machine.state)))
                self.on_collision(r.stamp_s, bool(r.collision), int(r.kind))
            for r in self.bump.add_imu(t, accel, gyro):
                self.on_bumpiness(r.newest_stamp_s, float(r.angular_speed_radps), bool(r.bumpy))

    return lambda on_collision, on_bumpiness: Recording(detector, profile, on_collision, on_bumpiness,
                                                        config=config)


def _stretches(mask, dt, min_s):
    """Total length [s] of the runs of True in mask (samples dt apart) that last at least min_s."""
    total, n = 0.0, 0
    for x in list(mask) + [False]:
        if x:
            n += 1
        else:
            if n * dt >= min_s:
                total += n * dt
            n = 0
    return total


def _window_means(t, x, ends, length_s):
    """Mean of x over [end - length_s, end) for each end (t sorted); NaN where empty."""
    c = np.concatenate([[0.0], np.cumsum(x)])
    i, j = np.searchsorted(t, ends - length_s), np.searchsorted(t, ends)
    out = np.full(len(ends), np.nan)
    ok = j > i
    out[ok] = (c[j[ok]] - c[i[ok]]) / (j[ok] - i[ok])
    return out


def _close_gaps(mask, t, gap_s):
    """mask with its runs of False shorter than gap_s between two True ones set True."""
    out = mask.copy()
    idx = np.nonzero(mask)[0]
    for a, b in zip(idx[:-1], idx[1:]):
        if b > a + 1 and t[b] - t[a] < gap_s:
            out[a:b] = True
    return out


def thick_grass_entries(tg, speed, terrain, drv, onsets):
    """How each entry into thick grass while driving ended (the module docstring): {'entries', 'crossed',
    kind: count for each first onset, 'entry_to_stuck_s', 'entry_to_stuck_m' (one per stuck entry)};
    onsets: [(stamp, kind name)] collision onsets while DRIVING, in time order."""
    from badgr_sim.world import TERRAIN_IDS
    thick = _close_gaps(terrain == TERRAIN_IDS['thick_grass'], tg, THICK_GAP_S)
    out = {'entries': 0, 'crossed': 0, 'entry_to_stuck_s': [], 'entry_to_stuck_m': []}
    dist = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(tg))])
    starts = np.nonzero(thick[1:] & ~thick[:-1] & drv[1:])[0] + 1
    on_t = np.array([t for t, _ in onsets])
    for i in starts:
        out['entries'] += 1
        left = np.nonzero(~thick[i:] | ~drv[i:])[0]
        t_end = tg[i + left[0]] if len(left) else np.inf
        k = np.searchsorted(on_t, tg[i])
        if k < len(on_t) and on_t[k] <= t_end:
            kind = onsets[k][1]
            out[kind] = out.get(kind, 0) + 1
            if kind == 'stuck':
                out['entry_to_stuck_s'].append(round(float(on_t[k] - tg[i]), 2))
                j = min(np.searchsorted(tg, on_t[k]), len(tg) - 1)
                out['entry_to_stuck_m'].append(round(float(dist[j] - dist[i]), 2))
        else:
            out['crossed'] += 1
    return out


def metrics(rec, quiet_gyro_radps, min_cmd_speed_mps):
    """The module docstring's measures of one recorded run, as a dict."""
    gt, imu, pub, ticks = (np.asarray(a, float) for a in (rec.gt, rec.imu, rec.pub, rec.ticks))
    tg, speed, terrain = gt[:, 0], gt[:, 1], gt[:, 2].astype(int)
    dt = float(np.median(np.diff(tg)))

    def driving_at(t):
        k = np.clip(np.searchsorted(ticks[:, 0], t, side='right') - 1, 0, len(ticks) - 1)
        return (ticks[k, 1] == int(State.DRIVING)) & (ticks[k, 2] >= min_cmd_speed_mps)

    drv = driving_at(tg)
    pinned_s = _stretches(drv & (speed < PINNED_SPEED_MPS), dt, PINNED_MIN_S)
    onsets = {'quiet_stopped': 0, 'quiet_moving': 0}
    by_kind = {v: 0 for v in KINDS.values()}
    collision_onsets = []
    if len(pub):
        coll, quiet, in_drive = pub[:, 1] > 0, pub[:, 3] > 0, pub[:, 4] == int(State.DRIVING)
        for i in np.nonzero(coll & ~np.concatenate([[False], coll[:-1]]) & in_drive)[0]:
            kind = KINDS.get(int(pub[i, 2]), 'other')
            by_kind[kind] = by_kind.get(kind, 0) + 1
            collision_onsets.append((float(pub[i, 0]), kind))
        for i in np.nonzero(quiet & ~np.concatenate([[False], quiet[:-1]]) & in_drive)[0]:
            v = _window_means(tg, speed, np.array([pub[i, 0]]), MOVING_LOOKBACK_S)[0]
            onsets['quiet_moving' if v > MOVING_SPEED_MPS else 'quiet_stopped'] += 1
    # 1-s windows every 0.1 s, commanded forward for all of it (driving at both ends and in the middle)
    ends = np.arange(tg[0] + GYRO_WINDOW_S, tg[-1], 0.1)
    steady = driving_at(ends) & driving_at(ends - GYRO_WINDOW_S) & driving_at(ends - GYRO_WINDOW_S / 2)
    w = _window_means(imu[:, 0], imu[:, 1], ends, GYRO_WINDOW_S)
    v = _window_means(tg, speed, ends, GYRO_WINDOW_S)
    pinned_w, moving_w = w[steady & (v < PINNED_SPEED_MPS)], w[steady & (v > MOVING_SPEED_MPS)]

    def pct(a):
        return [round(float(x), 4) for x in np.percentile(a, [10, 50, 90])] if len(a) else None

    return {'driving_s': round(float(drv.sum() * dt), 1), 'pinned_s': round(pinned_s, 1),
            'quiet_onsets': onsets, 'onsets': by_kind,
            'gyro_pinned_p10_50_90': pct(pinned_w), 'gyro_moving_p10_50_90': pct(moving_w),
            'moving_windows': int(len(moving_w)),
            'thick_grass': thick_grass_entries(tg, speed, terrain, drv, collision_onsets),
            'moving_windows_quiet': int(np.sum(moving_w < quiet_gyro_radps)) if quiet_gyro_radps > 0 else 0}


def truth_run(run, plan, config=None, progress=None):
    """Drive one plan run (generate.plan.WorldRun, detector imu or both) with ground truth and return
    metrics(); config: {detector: thresholds} (default badgr_drivers' config/detectors.yaml)."""
    from badgr_drivers.params import merged, thresholds
    from badgr_learning.generate.world_run import WorldRun
    from badgr_learning.profile import load_profile
    from badgr_learning.settings import ExportSettings
    if run.detector not in ('imu', 'both'):
        raise ValueError('run %s uses detector %s: the check needs the IMU detector (imu or both)'
                         % (run.name, run.detector))
    config = config if config is not None else thresholds()
    profile = load_profile('sim')
    rec = _Recorder()

    class Run(WorldRun):
        def on_ground_truth(self, samples):
            rec.gt.extend((g.stamp, float(np.linalg.norm(g.linear_velocity_body[:2])), int(g.terrain))
                          for g in samples)

        def _tick(self, t, prev_state, next_status_t):
            out = super()._tick(t, prev_state, next_status_t)
            rec.ticks.append((t, int(self.machine.state), float(self.s.cmd[-1][0])))
            return out

    wr = Run(run, plan, ExportSettings.from_dict(plan.export), profile, _detectors(run.detector, profile,
             config, rec), progress=progress, ground_truth=True, render=False)
    rec.machine = wr.machine
    _, _, summary = wr.run()
    imu_cfg = merged(config, profile)['imu_collision_detector']
    out = {'run': run.name, 'sim_s': round(summary['sim_s'], 1), 'collisions': summary['collisions']}
    out.update(metrics(rec, float(imu_cfg['quiet_gyro_radps']), float(imu_cfg['min_cmd_speed_mps'])))
    return out


def config_with(overrides):
    """badgr_drivers' config/detectors.yaml with ``overrides`` ({section: {name: value}}) applied; ValueError
    naming an unknown section or threshold."""
    from badgr_drivers.params import thresholds
    config = thresholds()
    for section, values in overrides.items():
        if section not in config:
            raise ValueError('--set: no section %r in detectors.yaml (%s)' % (section, ', '.join(config)))
        unknown = sorted(set(values) - set(config[section]))
        if unknown:
            raise ValueError('--set: %s.%s is not a threshold of detectors.yaml' % (section, unknown[0]))
        config[section] = dict(config[section], **values)
    return config
