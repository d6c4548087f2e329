"""Experiment descriptions: load and validate the YAML, expand it into episodes, derive seeds, shard.

ROS-free (yaml, numpy and badgr_sim's world module only). See the package README for the schema.
"""
import hashlib
import math
import os
import re
import xml.etree.ElementTree as ET

import yaml

from badgr_eval import entries as E
from badgr_eval import schema as S
from badgr_eval.schema import ExperimentError, read_yaml

#: keys the planner takes as launch args (navigate.launch sets them as <param> after loading the override
#: YAML, so an override file cannot change them): the runner passes these as launch args instead.
PLANNER_LAUNCH_ARGS = ("rate", "alpha_pos", "alpha_bumpy")

TOP_KEYS = {"name", "description", "worlds", "methods", "runs", "sim_time_cap_s", "rtf", "goal_radius_m",
            "gps_allowance_m", "seed", "detectors", "detector", "trapped_window_s", "trapped_distance_m",
            "stale_error_s", "lockstep", "latency_s"}
PAIR_KEYS = {"start", "goal", "note"}

DEFAULTS = {
    "runs": 1,
    "sim_time_cap_s": 120.0,      # [s of sim time]
    "rtf": 2.0,                   # cap on the sim's real-time factor [-]
    "goal_radius_m": None,        # ground-truth success radius; None = the planner's goal_radius_m
    "gps_allowance_m": None,      # None = 95 % radius of the sim's GPS error (see gps_allowance_m())
    "seed": 0,                    # base of the noise and planner seeds
    "detectors": True,            # badgr_drivers' detectors (the bumpiness figure needs them)
    "detector": "lidar",
    "trapped_window_s": 20.0,     # trapped: less than trapped_distance_m of displacement in this window [s]
    "trapped_distance_m": 0.5,
    "stale_error_s": 10.0,        # error: the planner stopped for stale inputs this long [s of sim time]
    "lockstep": False,            # true: the sim waits for the planner every control period (no rtf)
    "latency_s": None,            # lockstep: command latency [s of sim time]; None = LOCKSTEP_LATENCY_S
}
#: latency_s of a lockstep experiment that sets none: navigate.launch's default [s of sim time]
LOCKSTEP_LATENCY_S = 0.05


def _xy(where, v, n):
    names = ("x", "y", "yaw")[:n]
    if isinstance(v, dict):
        S.unknown_keys(where, v, set(names))
        missing = [k for k in names if k not in v and not (k == "yaw" and n == 3)]
        if missing:
            S.fail("%s.%s" % (where, missing[0]), "missing")
        vals = [v.get(k, 0.0) for k in names]
    elif isinstance(v, (list, tuple)) and len(v) in ((2, 3) if n == 3 else (2,)):
        vals = list(v) + ([0.0] if len(v) < n else [])
    else:
        S.fail(where, "expected [%s] or {%s}, got %r" % (", ".join(names), ", ".join(names), v))
    return [S.number("%s.%s" % (where, k), x) for k, x in zip(names, vals)]


def package_path(pkg):
    import rospkg
    return rospkg.RosPack().get_path(pkg)


def default_model():
    """The shipped default model of policy badgr (navigate.launch's default)."""
    return os.path.join(package_path("badgr_planner"), "models", "default", "model.pt")


def sim_settings():
    """GPS origin and noise of the simulator: sim.launch's defaults and badgr_sim/config/sim.yaml."""
    root = package_path("badgr_sim")
    launch = ET.parse(os.path.join(root, "launch", "sim.launch")).getroot()
    args = {a.get("name"): a.get("default") for a in launch.iter("arg")}
    with open(os.path.join(root, "config", "sim.yaml")) as f:
        cfg = yaml.safe_load(f)
    return {"gps_origin_lat_deg": float(args["gps_origin_lat"]),
            "gps_origin_lon_deg": float(args["gps_origin_lon"]),
            "gps_noise_m": float(cfg["gps_noise_m"]), "gps_bias_m": float(cfg["gps_bias_m"])}


def planner_defaults():
    with open(os.path.join(package_path("badgr_planner"), "config", "planner.yaml")) as f:
        return yaml.safe_load(f)


def gps_allowance_m(gps_noise_m, gps_bias_m):
    """95 % radius of the sim's GPS position error: white noise and a wandering bias, both Gaussian per axis,
    give a per-axis std s = sqrt(noise^2 + bias^2); the radius of a 2-D Gaussian holding 95 % is
    s * sqrt(-2 ln 0.05) = 2.448 s (0.5 m and 1.0 m: s = 1.118 m, 2.74 m)."""
    return math.hypot(gps_noise_m, gps_bias_m) * math.sqrt(-2.0 * math.log(0.05))


def load(path, sim=None, planner=None, check_free=True):
    """Read and validate an experiment YAML; returns the normalised experiment dict.
    sim / planner: sim_settings() / planner_defaults() (read from the packages when None)."""
    raw = read_yaml(path, ExperimentError)
    try:
        return validate(raw, base_dir=os.path.dirname(os.path.abspath(path)),
                        default_name=os.path.splitext(os.path.basename(path))[0], sim=sim, planner=planner,
                        check_free=check_free)
    except ExperimentError as e:
        raise ExperimentError("%s: %s" % (path, e))


def validate(raw, base_dir=".", default_name="experiment", sim=None, planner=None, check_free=True):
    """Validate a parsed experiment; raise ExperimentError (one line, naming the key) on the first problem:
    the top-level settings, then the worlds with their pairs, then the methods."""
    if not isinstance(raw, dict):
        S.fail("experiment", "expected a mapping at the top level, got %r" % type(raw).__name__)
    S.unknown_keys("", raw, TOP_KEYS)
    for k in ("worlds", "methods"):
        if k not in raw:
            S.fail(k, "missing (required)")
    if planner is None:
        planner = planner_defaults()
    exp = settings(raw, default_name, sim, planner)
    if exp["lockstep"]:
        for i, m in enumerate(raw["methods"] if isinstance(raw["methods"], list) else []):
            if isinstance(m, dict) and "rtf" in m:
                S.fail("methods[%d].rtf" % i, "not used with lockstep: true (the planner paces the "
                       "simulator); remove it")
    exp["worlds"] = E.worlds("worlds", raw["worlds"], base_dir, extra_keys=("pairs",),
                             each=lambda where, w, entry: world_with_pairs(where, w, entry, check_free))
    exp["methods"] = E.methods("methods", raw["methods"], base_dir, planner=planner, default_rtf=exp["rtf"])
    return exp


def settings(raw, default_name, sim, planner):
    """The experiment's top-level settings (every key but worlds and methods) with their defaults:
    goal_radius_m the planner's, gps_allowance_m from the sim's GPS error (``sim``: sim_settings(), read
    when None)."""
    exp = dict(DEFAULTS)
    exp.update({k: v for k, v in raw.items() if k not in ("worlds", "methods")})
    exp["name"] = S.name("name", raw.get("name", default_name))
    exp["description"] = str(raw.get("description", ""))
    exp["runs"] = S.number("runs", exp["runs"], lo=1, integer=True)
    exp["sim_time_cap_s"] = S.number("sim_time_cap_s", exp["sim_time_cap_s"], lo=0, lo_open=True)
    exp["rtf"] = S.number("rtf", exp["rtf"], lo=0)
    exp["lockstep"], exp["latency_s"] = lockstep(raw)
    if exp["lockstep"]:
        exp["rtf"] = 0.0      # as fast as the machine computes: the sim waits for the planner instead
    exp["seed"] = S.number("seed", exp["seed"], lo=0, integer=True)
    for k in ("trapped_window_s", "trapped_distance_m", "stale_error_s"):
        exp[k] = S.number(k, exp[k], lo=0, lo_open=True)
    if not isinstance(exp["detectors"], bool):
        S.fail("detectors", "expected true or false, got %r" % (exp["detectors"],))
    E.detector("detector", exp["detector"])
    if exp["goal_radius_m"] is None:
        exp["goal_radius_m"] = float(planner.get("goal_radius_m", 2.0))
    exp["goal_radius_m"] = S.number("goal_radius_m", exp["goal_radius_m"], lo=0, lo_open=True)
    if exp["gps_allowance_m"] is None:
        if sim is None:
            sim = sim_settings()
        exp["gps_allowance_m"] = round(gps_allowance_m(sim["gps_noise_m"], sim["gps_bias_m"]), 3)
    exp["gps_allowance_m"] = S.number("gps_allowance_m", exp["gps_allowance_m"], lo=0)
    exp["planner_rate_hz"] = float(planner.get("rate", 4.0))
    return exp


def lockstep(raw):
    """(lockstep, latency_s) of an experiment: lockstep true or false (default false); latency_s in [0, 1] s
    with lockstep (default LOCKSTEP_LATENCY_S), None without. rtf has no meaning in lockstep: refused."""
    on = raw.get("lockstep", DEFAULTS["lockstep"])
    if not isinstance(on, bool):
        S.fail("lockstep", "expected true or false, got %r" % (on,))
    latency = raw.get("latency_s")
    if not on:
        if latency is not None:
            S.fail("latency_s", "only used with lockstep: true (in real time the planner's own delay "
                   "applies)")
        return False, None
    if "rtf" in raw:
        S.fail("rtf", "not used with lockstep: true (the planner paces the simulator); remove it")
    if latency is None:
        latency = LOCKSTEP_LATENCY_S
    return True, S.number("latency_s", latency, lo=0, hi=1.0)


def world_with_pairs(where, w, entry, check_free=True):
    """An experiment's world: the entry (entries.world), its world description and its start/goal pairs,
    each (with check_free) on free ground of that world."""
    world = E.load_world(where, entry["source"])
    return dict(entry, world=world, pairs=pairs(where + ".pairs", w.get("pairs"), world, entry["name"],
                                                check_free))


def pairs(where, items, world, world_name, check_free=True):
    """A world's start/goal pairs: ``{start: [x, y, yaw], goal: [x, y]}`` (or {x, y, yaw} mappings)."""
    from badgr_sim import world as W
    if not isinstance(items, list) or not items:
        S.fail(where, "expected a non-empty list of {start, goal}")
    terrain = W.terrain_map(world) if check_free else None
    out = []
    for j, p in enumerate(items):
        pw = "%s[%d]" % (where, j)
        if not isinstance(p, dict):
            S.fail(pw, "expected {start: [x, y, yaw], goal: [x, y]}, got %r" % (p,))
        S.unknown_keys(pw, p, PAIR_KEYS)
        for k in ("start", "goal"):
            if k not in p:
                S.fail("%s.%s" % (pw, k), "missing")
        sx, sy, syaw = _xy(pw + ".start", p["start"], 3)
        gx, gy = _xy(pw + ".goal", p["goal"], 2)
        if check_free:
            for k, (x, y) in (("start", (sx, sy)), ("goal", (gx, gy))):
                if not W.is_free(world, x, y, terrain=terrain):
                    S.fail("%s.%s" % (pw, k), "(%.2f, %.2f) is not free in world %s (outside, within %.2f m "
                           "of an obstacle, or on thick grass)" % (x, y, world_name, W.ROBOT_RADIUS_M))
        out.append({"start": {"x": sx, "y": sy, "yaw": syaw}, "goal": {"x": gx, "y": gy},
                    "note": str(p.get("note", ""))})
    return out


def derive_seeds(base, run):
    """(noise_seed, planner_seed) of run index `run`: the same for every method, world and pair, so methods
    meet the same sensor noise and sampling streams (common random numbers) and runs differ from each
    other."""
    return base + 1 + run, base + 10001 + run


def episode_id(world, pair, method, run):
    return "%s__p%02d__%s__r%02d" % (world, pair, method, run)


def episodes(exp):
    """Every episode of the experiment, in a fixed order (world, pair, run, method)."""
    out = []
    for w in exp["worlds"]:
        for j, pair in enumerate(w["pairs"]):
            for r in range(exp["runs"]):
                noise, plan = derive_seeds(exp["seed"], r)
                for m in exp["methods"]:
                    out.append({"id": episode_id(w["name"], j, m["name"], r), "world": w["name"], "pair": j,
                                "run": r, "method": m["name"], "noise_seed": noise, "planner_seed": plan,
                                "start": pair["start"], "goal": pair["goal"]})
    return out


def select_methods(eps, exp, methods):
    """The episodes of the named methods (None: all); an unknown name is an ExperimentError."""
    if not methods:
        return eps
    known = [m["name"] for m in exp["methods"]]
    for name in methods:
        if name not in known:
            raise ExperimentError("--methods: no method %r in the experiment (it has %s)"
                                  % (name, ", ".join(known)))
    return [e for e in eps if e["method"] in methods]


def parse_shard(text):
    """'K/N' (1 <= K <= N) -> (K, N)."""
    m = re.match(r"^\s*(\d+)\s*/\s*(\d+)\s*$", text or "")
    if not m:
        raise ExperimentError("--shard: expected K/N with 1 <= K <= N, got %r" % (text,))
    k, n = int(m.group(1)), int(m.group(2))
    if not (1 <= k <= n):
        raise ExperimentError("--shard: expected K/N with 1 <= K <= N, got %r" % (text,))
    return k, n


def shard(items, k, n):
    """Shard K of N (1-based): every N-th item starting at K-1, so each shard gets a mix of methods and pairs
    and the N shards partition the list."""
    return [e for i, e in enumerate(items) if i % n == k - 1]


def world_digest(world):
    """Short content hash of a world description (records name it so merged runs can be checked)."""
    return hashlib.sha256(yaml.safe_dump(world, sort_keys=True).encode()).hexdigest()[:12]
