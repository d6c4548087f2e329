"""The generate plan: one YAML (world types x seeds x duration, the camera, overrides), validated and
expanded into world runs (`load_plan`, `Plan.runs`), and a shard of them (`shard_runs`).

Plan keys (an unknown key, a wrong type or an impossible value is a PlanError naming the file and key):

    camera: pinhole            # pinhole | fisheye (the simulator's 170-degree equidistant camera)
    duration_s: 300            # sim seconds per world run (an entry may set its own)
    worlds:                    # runs in this order: each entry's seeds in turn
      - {world: urban, seeds: [1, 2, 3], detector: lidar}
      - {world: offroad, seeds: "1-6", detector: imu, duration_s: 600}
      - {world: offroad_dense, world_seed: 9, seeds: "0-3", detector: imu}     # one world, 4 runs
      - {name: r01_mine_c00, world_file: worlds/mine.yaml, seed: 2000}      # a world YAML, one run
    sim: {}                    # badgr_sim SimConfig overrides (names of config/sim.yaml)
    collector: {}              # collector parameter overrides (names of config/collector.yaml)
    export: {}                 # export settings overrides (names of the export settings)

An entry's world is a world type (`world`) or a world YAML (`world_file`, relative to the plan's folder);
its runs are `seeds` (a list or ranges) or one `seed`. A run's seed is the random walk's and the sensor
noise's; with `world:` alone it is the world's too, as `collect.launch seed:=` (the run is named
`<world>_s<seed>`); `world_seed:` fixes the world instead (`<world>_w<world_seed>_s<seed>`), and a world YAML
carries its own (`<file stem>_s<seed>`), so several runs of one world differ in the walk and the noise only.
`name:` (with `seed:`) names the run. One dataset file `<name>.h5` per run.
"""
import copy
import dataclasses
import os
import re

from badgr_learning.fileio import sha256_file, sha256_json

CAMERAS = ('pinhole', 'fisheye')
DETECTORS = ('lidar', 'imu', 'both')
PLAN_KEYS = ('camera', 'duration_s', 'worlds', 'sim', 'collector', 'export')
ENTRY_KEYS = ('world', 'seeds', 'detector', 'duration_s', 'world_seed', 'world_file', 'seed', 'name')
#: a run's name becomes its file's name
NAME_RE = re.compile(r'^[A-Za-z0-9_][A-Za-z0-9_.-]*$')


class PlanError(ValueError):
    """A plan that cannot be run: one line naming the file and the key."""


@dataclasses.dataclass(frozen=True)
class WorldRun:
    """One world run of a plan: a world driven for duration_s of sim time with the random walk and sensor
    noise of ``seed``. The world: type ``world`` generated from ``world_seed`` (None: ``seed``), or the
    world YAML ``world_file`` (an absolute path; ``world`` is then its file stem) whose content has
    ``world_sha256``."""
    name: str
    world: str
    seed: int
    detector: str
    duration_s: float
    camera: str
    world_seed: int = None
    world_file: str = None
    world_sha256: str = None

    def run_dict(self):
        """The run as data: its fields, those of the world's own seed or file only when set (a run of the
        original form, world and seed one, keeps the spec and digest it always had). The world file by its
        name and content, not where it lies."""
        d = dataclasses.asdict(self)
        for k in ('world_seed', 'world_file', 'world_sha256'):
            if d[k] is None:
                del d[k]
        if self.world_file is not None:
            d['world_file'] = os.path.basename(self.world_file)
        return d

    def spec(self, plan):
        """Everything this run's file depends on besides the code: its own fields and the plan's overrides
        (hashed into the file's source_sha256, so a changed plan entry is regenerated)."""
        return {'run': self.run_dict(), 'sim': plan.sim, 'collector': plan.collector,
                'export': plan.export}

    def world_description(self):
        """badgr_sim's world description of this run (a world file must still have its sha256)."""
        from badgr_sim import world as W
        if self.world_file is None:
            return W.generate(self.world, self.seed if self.world_seed is None else self.world_seed)
        if sha256_file(self.world_file) != self.world_sha256:
            raise PlanError('run %s: world file %s changed since the plan was read'
                            % (self.name, self.world_file))
        return W.load(self.world_file)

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


def _int_seed(v, where):
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise PlanError('%s must be an integer >= 0, got %r' % (where, v))
    return v


def _entry_world(e, where, base_dir):
    """(world type or file stem, world_seed, world_file, world_sha256) of a plan entry."""
    import yaml
    from badgr_sim import world as W
    if ('world' in e) == ('world_file' in e):
        raise PlanError('%s: give world (a world type) or world_file (a world YAML), not %s'
                        % (where, 'both' if 'world' in e else 'neither'))
    if 'world' in e:
        if e['world'] not in W.WORLD_TYPES:
            raise PlanError('%s: world must be one of %s, got %r' % (where, ', '.join(W.WORLD_TYPES),
                                                                     e['world']))
        ws = _int_seed(e['world_seed'], where + ': world_seed') if 'world_seed' in e else None
        return e['world'], ws, None, None
    if 'world_seed' in e:
        raise PlanError('%s: world_seed: a world YAML carries its own world; drop world_seed' % where)
    f = e['world_file']
    if not isinstance(f, str) or not f:
        raise PlanError('%s: world_file must be the path of a world YAML, got %r' % (where, f))
    path = os.path.normpath(os.path.join(base_dir, os.path.expanduser(f)))
    try:
        W.load(path)
    except OSError as ex:
        raise PlanError('%s: world_file %s: %s' % (where, path, ex.strerror))
    except (ValueError, KeyError, TypeError, yaml.YAMLError) as ex:   # WorldError, a bad field
        raise PlanError('%s: world_file %s: not a world description: %s'
                        % (where, path, ' '.join(str(ex).split())))
    stem = os.path.splitext(os.path.basename(path))[0]
    return stem, None, path, sha256_file(path)


def _entry_runs(e, where, camera, default_duration, base_dir):
    """The runs of one plan entry (see the module docstring)."""
    bad = sorted(set(e) - set(ENTRY_KEYS))
    if bad:
        raise PlanError('%s: unknown key %s (known: %s)' % (where, ', '.join(bad), ', '.join(ENTRY_KEYS)))
    world, world_seed, world_file, world_sha = _entry_world(e, where, base_dir)
    detector = e.get('detector', 'lidar')
    if detector not in DETECTORS:
        raise PlanError('%s: detector must be one of %s, got %r' % (where, ', '.join(DETECTORS), detector))
    duration = _duration(e['duration_s'], where + ': duration_s') if 'duration_s' in e else default_duration
    if ('seeds' in e) == ('seed' in e):
        raise PlanError('%s: give seeds (a list or ranges) or seed (one run), not %s'
                        % (where, 'both' if 'seeds' in e else 'neither'))
    if 'name' in e and 'seed' not in e:
        raise PlanError('%s: name names one run: give seed, not seeds' % where)
    seeds = [_int_seed(e['seed'], where + ': seed')] if 'seed' in e else _seeds(e['seeds'], where)
    runs = []
    for seed in seeds:
        if 'name' in e:
            name = str(e['name'])
            if not NAME_RE.match(name):
                raise PlanError('%s: name: use letters, digits, _ . - only (it names the file), got %r'
                                % (where, name))
        elif world_seed is not None:
            name = '%s_w%d_s%d' % (world, world_seed, seed)
        else:
            name = '%s_s%d' % (world, seed)
        runs.append(WorldRun(name, world, seed, detector, duration, camera, world_seed, world_file,
                             world_sha))
    return runs


def parse_plan(d, source='plan', base_dir='.'):
    """A Plan from a mapping (a loaded YAML); world files relative to ``base_dir``. Raises PlanError."""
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
        for run in _entry_runs(e, where, camera, default_duration, base_dir):
            if run.name in names:
                raise PlanError('%s: run %s is listed twice' % (where, run.name))
            names.add(run.name)
            runs.append(run)
    return Plan(source, camera, runs, d['sim'], d['collector'], d['export'])


def load_plan(path):
    """The plan in a YAML file (its world files relative to its folder). Raises PlanError naming the file."""
    import yaml
    try:
        with open(path) as f:
            d = yaml.safe_load(f)
    except OSError as e:
        raise PlanError('plan %s: %s' % (path, e.strerror))
    except yaml.YAMLError as e:
        raise PlanError('plan %s: not valid YAML: %s' % (path, ' '.join(str(e).split())))
    return parse_plan(d, 'plan %s' % path, os.path.dirname(os.path.abspath(path)))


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
