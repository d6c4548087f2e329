"""The generate plan: one YAML (world types x seeds x duration, the camera, overrides), validated and
expanded into world runs (`load_plan`, `Plan.runs`), and a shard of them (`shard_runs`).

Plan keys (an unknown key, a wrong type or an impossible value is a PlanError naming the file and key):

    camera: pinhole            # pinhole | fisheye (the simulator's 170-degree equidistant camera)
    duration_s: 300            # sim seconds per world run (an entry may set its own)
    worlds:                    # runs in this order: each entry's seeds in turn
      - {world: urban, seeds: [1, 2, 3], detector: lidar}
      - {world: offroad, seeds: "1-6", detector: imu, duration_s: 600}
    sim: {}                    # badgr_sim SimConfig overrides (names of config/sim.yaml)
    collector: {}              # collector parameter overrides (names of config/collector.yaml)
    export: {}                 # export settings overrides (names of the export settings)

A run is named `<world>_s<seed>` (one dataset file `<name>.h5`); its seed is the world's, the sensor
noise's and the random walk's, as `collect.launch seed:=`.
"""
import copy
import dataclasses

from badgr_learning.fileio import sha256_json

CAMERAS = ('pinhole', 'fisheye')
DETECTORS = ('lidar', 'imu', 'both')
PLAN_KEYS = ('camera', 'duration_s', 'worlds', 'sim', 'collector', 'export')
ENTRY_KEYS = ('world', 'seeds', 'detector', 'duration_s')


class PlanError(ValueError):
    """A plan that cannot be run: one line naming the file and the key."""


@dataclasses.dataclass(frozen=True)
class WorldRun:
    """One world run of a plan: a world type and seed driven for duration_s of sim time."""
    name: str
    world: str
    seed: int
    detector: str
    duration_s: float
    camera: str

    def spec(self, plan):
        """Everything this run's file depends on besides the code: its own fields and the plan's overrides
        (hashed into the file's source_sha256, so a changed plan entry is regenerated)."""
        return {'run': dataclasses.asdict(self), 'sim': plan.sim, 'collector': plan.collector,
                'export': plan.export}

    def digest(self, plan):
        return sha256_json(self.spec(plan))


@dataclasses.dataclass
class Plan:
    source: str
    camera: str
    runs: list
    sim: dict
    collector: dict
    export: dict


def _seeds(v, where):
    """[1, 2] or 3 or "1-6" or "1-4, 9" -> sorted unique list of ints >= 0."""
    if isinstance(v, bool):
        raise PlanError('%s: seeds must be a list of integers or ranges like "1-6", got %r' % (where, v))
    if isinstance(v, int):
        v = [v]
    if isinstance(v, str):
        v = [s.strip() for s in v.split(',') if s.strip()]
    if not isinstance(v, list) or not v:
        raise PlanError('%s: seeds must be a non-empty list of integers or ranges like "1-6", got %r'
                        % (where, v))
    out = []
    for s in v:
        if isinstance(s, int) and not isinstance(s, bool):
            out.append(s)
            continue
        lo, sep, hi = str(s).partition('-')
        try:
            out += list(range(int(lo), int(hi) + 1)) if sep else [int(lo)]
        except ValueError:
            raise PlanError('%s: seed %r is neither an integer nor a range like "1-6"' % (where, s))
    if min(out) < 0:
        raise PlanError('%s: seeds must be >= 0, got %d' % (where, min(out)))
    return sorted(set(out))


def _duration(v, where):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
        raise PlanError('%s: duration_s must be a number > 0 [s of sim time], got %r' % (where, v))
    return float(v)


def _check_overrides(d, source):
    """sim, collector and export overrides are checked by their own owners' validation."""
    from badgr_sim.simulator import ConfigError, SimConfig
    from badgr_learning.collector.params import split_params
    from badgr_learning.settings import ExportSettings
    try:
        SimConfig.from_dict(d['sim'])
    except (ConfigError, ValueError, TypeError) as e:
        raise PlanError('%s: sim: %s' % (source, e))
    try:
        split_params(dict(d['collector']))
    except ValueError as e:
        raise PlanError('%s: collector: %s' % (source, e))
    try:
        ExportSettings.from_dict(d['export'], source='%s: export' % source)
    except ValueError as e:
        raise PlanError(str(e))


def parse_plan(d, source='plan'):
    """A Plan from a mapping (a loaded YAML). Raises PlanError."""
    from badgr_sim import world as W
    if not isinstance(d, dict):
        raise PlanError('%s: expected a mapping with worlds:, got %s' % (source, type(d).__name__))
    unknown = sorted(set(d) - set(PLAN_KEYS))
    if unknown:
        raise PlanError('%s: unknown key %s (known: %s)' % (source, ', '.join(unknown), ', '.join(PLAN_KEYS)))
    d = copy.deepcopy(d)
    camera = d.get('camera', 'pinhole')
    if camera not in CAMERAS:
        raise PlanError('%s: camera must be one of %s, got %r' % (source, ', '.join(CAMERAS), camera))
    default_duration = _duration(d.get('duration_s', 300.0), '%s: duration_s' % source)
    for k in ('sim', 'collector', 'export'):
        d[k] = d.get(k) or {}
        if not isinstance(d[k], dict):
            raise PlanError('%s: %s must be a mapping of overrides, got %r' % (source, k, d[k]))
    if 'camera_model' in d['sim']:
        raise PlanError('%s: sim: camera_model is the plan\'s camera: key' % source)
    for k in ('seed', 'duration_s', 'robot'):
        if k in d['collector']:
            raise PlanError('%s: collector: %s is set per run by the plan' % (source, k))
    _check_overrides(d, source)
    worlds = d.get('worlds')
    if not isinstance(worlds, list) or not worlds:
        raise PlanError('%s: worlds must be a non-empty list of {world, seeds, detector}' % source)
    runs, names = [], set()
    for i, e in enumerate(worlds):
        where = '%s: worlds[%d]' % (source, i)
        if not isinstance(e, dict):
            raise PlanError('%s: expected {world, seeds, detector}, got %r' % (where, e))
        bad = sorted(set(e) - set(ENTRY_KEYS))
        if bad:
            raise PlanError('%s: unknown key %s (known: %s)' % (where, ', '.join(bad), ', '.join(ENTRY_KEYS)))
        if e.get('world') not in W.WORLD_TYPES:
            raise PlanError('%s: world must be one of %s, got %r' % (where, ', '.join(W.WORLD_TYPES),
                                                                     e.get('world')))
        detector = e.get('detector', 'lidar')
        if detector not in DETECTORS:
            raise PlanError('%s: detector must be one of %s, got %r'
                            % (where, ', '.join(DETECTORS), detector))
        duration = _duration(e['duration_s'], where + ': duration_s') if 'duration_s' in e \
            else default_duration
        for seed in _seeds(e.get('seeds'), where):
            name = '%s_s%d' % (e['world'], seed)
            if name in names:
                raise PlanError('%s: run %s is listed twice' % (where, name))
            names.add(name)
            runs.append(WorldRun(name, e['world'], seed, detector, duration, camera))
    return Plan(source, camera, runs, d['sim'], d['collector'], d['export'])


def load_plan(path):
    """The plan in a YAML file. Raises PlanError naming the file."""
    import yaml
    try:
        with open(path) as f:
            d = yaml.safe_load(f)
    except OSError as e:
        raise PlanError('plan %s: %s' % (path, e.strerror))
    except yaml.YAMLError as e:
        raise PlanError('plan %s: not valid YAML: %s' % (path, ' '.join(str(e).split())))
    return parse_plan(d, 'plan %s' % path)


def parse_shard(text):
    """"K/N" -> (K, N) with 0 <= K < N. Raises PlanError."""
    k, sep, n = str(text).partition('/')
    try:
        k, n = int(k), int(n)
    except ValueError:
        sep = ''
    if not sep or n < 1 or not 0 <= k < n:
        raise PlanError('--shard must be K/N with 0 <= K < N (e.g. 0/4 .. 3/4), got %r' % (text,))
    return k, n


def shard_runs(runs, shard):
    """Every N-th run from the K-th (0-based), shard = (K, N): N shards split a plan without overlap."""
    k, n = shard
    return [r for i, r in enumerate(runs) if i % n == k]
