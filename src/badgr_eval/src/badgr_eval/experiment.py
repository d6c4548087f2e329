"""Experiment descriptions: load and validate the YAML, expand it into episodes, derive seeds, shard.

ROS-free (yaml, numpy and badgr_sim's world module only). See the package README for the schema.
"""
import hashlib
import math
import os
import re
import xml.etree.ElementTree as ET

import yaml

#: keys the planner takes as launch args (navigate.launch sets them as <param> after loading the override
#: YAML, so an override file cannot change them): the runner passes these as launch args instead.
PLANNER_LAUNCH_ARGS = ("rate", "alpha_pos", "alpha_bumpy")
#: planner parameters the runner owns (set from the method's policy/model and from the episode).
PLANNER_RESERVED = ("policy", "model", "goal", "seed")
POLICIES = ("badgr", "lidar", "naive")
DETECTORS = ("lidar", "imu", "both")

TOP_KEYS = {"name", "description", "worlds", "methods", "runs", "sim_time_cap_s", "rtf", "goal_radius_m",
            "gps_allowance_m", "seed", "detectors", "detector", "trapped_window_s", "trapped_distance_m",
            "stale_error_s"}
WORLD_KEYS = {"name", "type", "seed", "world", "pairs"}
PAIR_KEYS = {"start", "goal", "note"}
METHOD_KEYS = {"name", "policy", "model", "planner", "rtf"}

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
}

NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


class ExperimentError(ValueError):
    """An experiment description that cannot be run; str() is one line naming the bad key."""


def _err(where, what, error=ExperimentError):
    raise error("%s: %s" % (where, what))


def _number(where, v, lo=None, hi=None, integer=False, lo_open=False, error=ExperimentError):
    """A finite number (int with integer=True) within [lo, hi] (lo excluded with lo_open), else ``error``
    (an ExperimentError subclass) naming ``where``. Shared with the improve loop's YAML."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or \
            (isinstance(v, float) and not math.isfinite(v)):
        _err(where, "expected a number, got %r" % (v,), error)
    if integer and int(v) != v:
        _err(where, "expected an integer, got %r" % (v,), error)
    if lo is not None and (v < lo or (lo_open and v == lo)):
        _err(where, "must be %s %g, got %r" % (">" if lo_open else ">=", lo, v), error)
    if hi is not None and v > hi:
        _err(where, "must be <= %g, got %r" % (hi, v), error)
    return int(v) if integer else float(v)


def _unknown(where, d, allowed):
    for k in d:
        if k not in allowed:
            _err("%s.%s" % (where, k) if where else str(k),
                 "unknown key (known: %s)" % ", ".join(sorted(allowed)))


def _xy(where, v, n):
    names = ("x", "y", "yaw")[:n]
    if isinstance(v, dict):
        _unknown(where, v, set(names))
        missing = [k for k in names if k not in v and not (k == "yaw" and n == 3)]
        if missing:
            _err("%s.%s" % (where, missing[0]), "missing")
        vals = [v.get(k, 0.0) for k in names]
    elif isinstance(v, (list, tuple)) and len(v) in ((2, 3) if n == 3 else (2,)):
        vals = list(v) + ([0.0] if len(v) < n else [])
    else:
        _err(where, "expected [%s] or {%s}, got %r" % (", ".join(names), ", ".join(names), v))
    return [_number("%s.%s" % (where, k), x) for k, x in zip(names, vals)]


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


def read_yaml(path, error):
    """The parsed YAML file at ``path``; raises ``error(message)`` when it cannot be read or is not YAML."""
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise error("%s: cannot read: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise error("%s: not YAML: %s" % (path, " ".join(str(e).split())))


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
    """Validate a parsed experiment; raise ExperimentError (one line, naming the key) on the first problem."""
    from badgr_sim import world as W
    if not isinstance(raw, dict):
        _err("experiment", "expected a mapping at the top level, got %r" % type(raw).__name__)
    _unknown("", raw, TOP_KEYS)
    for k in ("worlds", "methods"):
        if k not in raw:
            _err(k, "missing (required)")
    exp = dict(DEFAULTS)
    exp.update({k: v for k, v in raw.items() if k not in ("worlds", "methods")})
    exp["name"] = str(raw.get("name", default_name))
    if not NAME_RE.match(exp["name"]):
        _err("name", "use letters, digits, _ . - only, got %r" % exp["name"])
    exp["description"] = str(raw.get("description", ""))
    exp["runs"] = _number("runs", exp["runs"], lo=1, integer=True)
    exp["sim_time_cap_s"] = _number("sim_time_cap_s", exp["sim_time_cap_s"], lo=0, lo_open=True)
    exp["rtf"] = _number("rtf", exp["rtf"], lo=0)
    exp["seed"] = _number("seed", exp["seed"], lo=0, integer=True)
    exp["trapped_window_s"] = _number("trapped_window_s", exp["trapped_window_s"], lo=0, lo_open=True)
    exp["trapped_distance_m"] = _number("trapped_distance_m", exp["trapped_distance_m"], lo=0, lo_open=True)
    exp["stale_error_s"] = _number("stale_error_s", exp["stale_error_s"], lo=0, lo_open=True)
    if not isinstance(exp["detectors"], bool):
        _err("detectors", "expected true or false, got %r" % (exp["detectors"],))
    if exp["detector"] not in DETECTORS:
        _err("detector", "expected one of %s, got %r" % (", ".join(DETECTORS), exp["detector"]))
    if planner is None:
        planner = planner_defaults()
    if exp["goal_radius_m"] is None:
        exp["goal_radius_m"] = float(planner.get("goal_radius_m", 2.0))
    exp["goal_radius_m"] = _number("goal_radius_m", exp["goal_radius_m"], lo=0, lo_open=True)
    if exp["gps_allowance_m"] is None:
        if sim is None:
            sim = sim_settings()
        exp["gps_allowance_m"] = round(gps_allowance_m(sim["gps_noise_m"], sim["gps_bias_m"]), 3)
    exp["gps_allowance_m"] = _number("gps_allowance_m", exp["gps_allowance_m"], lo=0)
    exp["planner_rate_hz"] = float(planner.get("rate", 4.0))

    # ---- worlds
    if not isinstance(raw["worlds"], list) or not raw["worlds"]:
        _err("worlds", "expected a non-empty list")
    worlds, names = [], set()
    for i, w in enumerate(raw["worlds"]):
        where = "worlds[%d]" % i
        if not isinstance(w, dict):
            _err(where, "expected a mapping, got %r" % (w,))
        _unknown(where, w, WORLD_KEYS)
        if ("type" in w) == ("world" in w):
            _err(where, "give either type (+ seed) or world (a world YAML path), not %s"
                 % ("both" if "type" in w else "neither"))
        if "type" in w:
            if w["type"] not in W.WORLD_TYPES:
                _err(where + ".type", "unknown world type %r (known: %s)"
                     % (w["type"], ", ".join(W.WORLD_TYPES)))
            seed = _number(where + ".seed", w.get("seed", 0), lo=0, integer=True)
            world = W.generate(w["type"], seed)
            name = str(w.get("name", "%s_%d" % (w["type"], seed)))
            source = {"type": w["type"], "seed": seed}
        else:
            if "seed" in w:
                _err(where + ".seed", "a world YAML carries its own seed; drop seed")
            p = w["world"]
            if not isinstance(p, str):
                _err(where + ".world", "expected a path, got %r" % (p,))
            p = p if os.path.isabs(p) else os.path.normpath(os.path.join(base_dir, p))
            try:
                world = W.load(p)
            except (OSError, W.WorldError, yaml.YAMLError, KeyError, TypeError) as e:
                _err(where + ".world", "cannot load %s: %s" % (p, e))
            name = str(w.get("name", os.path.splitext(os.path.basename(p))[0]))
            source = {"world": p}
        if not NAME_RE.match(name):
            _err(where + ".name", "use letters, digits, _ . - only, got %r" % name)
        if name in names:
            _err(where + ".name", "world name %r is used twice" % name)
        names.add(name)
        pairs_raw = w.get("pairs")
        if not isinstance(pairs_raw, list) or not pairs_raw:
            _err(where + ".pairs", "expected a non-empty list of {start, goal}")
        terrain = W.terrain_map(world) if check_free else None
        pairs = []
        for j, p in enumerate(pairs_raw):
            pw = "%s.pairs[%d]" % (where, j)
            if not isinstance(p, dict):
                _err(pw, "expected {start: [x, y, yaw], goal: [x, y]}, got %r" % (p,))
            _unknown(pw, p, PAIR_KEYS)
            for k in ("start", "goal"):
                if k not in p:
                    _err("%s.%s" % (pw, k), "missing")
            sx, sy, syaw = _xy(pw + ".start", p["start"], 3)
            gx, gy = _xy(pw + ".goal", p["goal"], 2)
            if check_free:
                for k, (x, y) in (("start", (sx, sy)), ("goal", (gx, gy))):
                    if not W.is_free(world, x, y, terrain=terrain):
                        _err("%s.%s" % (pw, k), "(%.2f, %.2f) is not free in world %s (outside, within "
                             "%.2f m of an obstacle, or on thick grass)" % (x, y, name, W.ROBOT_RADIUS_M))
            pairs.append({"start": {"x": sx, "y": sy, "yaw": syaw}, "goal": {"x": gx, "y": gy},
                          "note": str(p.get("note", ""))})
        worlds.append({"name": name, "source": source, "world": world, "pairs": pairs})
    exp["worlds"] = worlds

    # ---- methods
    if not isinstance(raw["methods"], list) or not raw["methods"]:
        _err("methods", "expected a non-empty list")
    methods, mnames = [], set()
    for i, m in enumerate(raw["methods"]):
        where = "methods[%d]" % i
        if not isinstance(m, dict):
            _err(where, "expected a mapping, got %r" % (m,))
        _unknown(where, m, METHOD_KEYS)
        if m.get("policy") not in POLICIES:
            _err(where + ".policy", "expected one of %s, got %r" % (", ".join(POLICIES), m.get("policy")))
        name = str(m.get("name", m["policy"]))
        if not NAME_RE.match(name):
            _err(where + ".name", "use letters, digits, _ . - only, got %r" % name)
        if name in mnames:
            _err(where + ".name", "method name %r is used twice" % name)
        mnames.add(name)
        model = m.get("model")
        if model is not None:
            if not isinstance(model, str):
                _err(where + ".model", "expected a path, got %r" % (model,))
            # $VAR / ${VAR} name models made outside the repository (experiments/self_improvement/)
            expanded = os.path.expandvars(model)
            if "$" in expanded:
                _err(where + ".model", "%r: environment variable not set" % model)
            model = expanded if os.path.isabs(expanded) else \
                os.path.normpath(os.path.join(base_dir, expanded))
        over = m.get("planner", {}) or {}
        if not isinstance(over, dict):
            _err(where + ".planner", "expected a mapping of planner parameters, got %r" % (over,))
        for k, v in over.items():
            if k in PLANNER_RESERVED:
                _err("%s.planner.%s" % (where, k), "set by the runner (use the method's policy/model, the "
                     "experiment's seed)")
            if k not in planner:
                _err("%s.planner.%s" % (where, k), "not a parameter in badgr_planner/config/planner.yaml")
            if isinstance(v, (dict, list)):
                _err("%s.planner.%s" % (where, k), "expected a scalar, got %r" % (v,))
        # a heavier policy (the learned planner) may need a lower rtf than the baselines to keep its rate
        rtf = exp["rtf"] if m.get("rtf") is None else _number(where + ".rtf", m["rtf"], lo=0)
        methods.append({"name": name, "policy": m["policy"], "model": model, "planner": dict(over),
                        "rtf": rtf})
    exp["methods"] = methods
    return exp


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
