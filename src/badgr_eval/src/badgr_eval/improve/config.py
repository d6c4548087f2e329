"""The improve loop's YAML: its defaults and its validation, one function per section (schema:
README_improve.md). World entries and the target experiment's methods are validated by badgr_eval.entries,
as in an experiment; the starting model and dataset by improve.contract. Every problem is a LoopError of
one line naming the key."""
import math
import os

import yaml

from badgr_eval import entries as E
from badgr_eval import schema as S
from badgr_eval.improve import contract
from badgr_eval.improve.errors import LoopError
from badgr_eval.schema import ExperimentError

TOP_KEYS = {"name", "description", "model", "data", "rounds", "collect", "export", "train", "evaluate"}
COLLECT_KEYS = {"worlds", "sim_time_s", "chunk_s", "rtf", "jobs", "min_free_gb", "mb_per_sim_min", "seed",
                "via", "camera"}
#: how the collect stage collects: generate (the simulator in-process, badgr_learning's generate) or ros
#: (collect_many: collect.launch runs and bags, then export; the path of a real robot)
VIAS = ("generate", "ros")
CAMERAS = ("pinhole", "fisheye")
#: collect keys that only a ROS collection uses
ROS_ONLY = {"rtf": "collect.launch's real-time factor cap (generate runs the simulator at machine speed)",
            "mb_per_sim_min": "the bag size estimate (generate's disk check bounds its HDF5 files by the "
                              "export settings' image size and rate)"}
EXPORT_KEYS = {"settings", "jobs"}
TRAIN_KEYS = {"config", "overrides", "holdout_fraction"}
EVAL_KEYS = {"experiment", "methods", "metric", "jobs"}
METRICS = ("success", "success_gt")
#: collect_many counts a run complete within 30 s of its duration: a shorter chunk would never count
#: (a ROS collection's bound; generate runs any duration)
MIN_CHUNK_S = 30.0

DEFAULTS = {
    "rounds": 1,
    "collect": {"via": "generate",       # generate (in-process simulator) | ros (collect_many + export)
                "camera": "pinhole",     # the sim camera: pinhole | fisheye (the 170-degree one)
                "sim_time_s": 3600.0,    # per target world and round [s of sim time]
                "chunk_s": 300.0,        # one collect_many run (one bag split) per chunk [s of sim time]
                "rtf": 4.0,              # cap on the sim's real-time factor during collection
                "jobs": 1,               # collect_many runs side by side
                "min_free_gb": 5.0,      # refuse to collect below this much free disk (plus the round's need)
                "mb_per_sim_min": 16.0,  # bag size estimate (measured 14.7-15.5 MB per minute of sim time)
                "seed": 0},              # base of the random-walk / sensor-noise seeds
    "export": {"settings": None, "jobs": 1},
    "train": {"config": None, "overrides": {}, "holdout_fraction": 0.25},
    "evaluate": {"methods": None, "metric": "success", "jobs": 1},
}


def _fail(where, what):
    S.fail(where, what, LoopError)


def _num(where, v, **kw):
    return S.number(where, v, error=LoopError, **kw)


def _path(where, v, base_dir, kind="file"):
    return S.path(where, v, base_dir, kind=kind, error=LoopError)


def _section(key, raw):
    """The section ``key`` of the loop with its defaults, refusing unknown keys."""
    allowed = {"collect": COLLECT_KEYS, "export": EXPORT_KEYS, "train": TRAIN_KEYS,
               "evaluate": EVAL_KEYS}[key]
    return dict(DEFAULTS[key], **S.mapping(key, raw, allowed, LoopError))


def load(path, check_model=True, check_data=True, overrides=None):
    """Load and validate a loop YAML; raises LoopError naming the key. ``overrides``: top-level keys that
    replace the file's (the command line's --model / --data; relative paths against the working directory)."""
    raw = S.read_yaml(path, LoopError)
    if overrides and isinstance(raw, dict):
        raw = dict(raw, **{k: os.path.abspath(v) for k, v in overrides.items() if v is not None})
    name = os.path.splitext(os.path.basename(path))[0]
    return validate(raw, os.path.dirname(os.path.abspath(path)), name, check_model, check_data)


def validate(raw, base_dir=".", default_name="loop", check_model=True, check_data=True):
    """The normalised loop: every section with its defaults, paths absolute (relative ones against
    ``base_dir``), ``train_config`` the effective training config; the starting model and dataset checked
    against it unless check_model / check_data is false."""
    raw = {} if raw is None else raw
    if not isinstance(raw, dict):
        _fail("loop", "expected a mapping at the top level, got %r" % type(raw).__name__)
    S.unknown_keys("", raw, TOP_KEYS, LoopError)
    for k in ("model", "data", "collect", "train", "evaluate"):
        if k not in raw:
            _fail(k, "missing")
    cfg = {"name": str(raw.get("name", default_name)), "description": raw.get("description", ""),
           "model": _path("model", raw["model"], base_dir),
           "data": _path("data", raw["data"], base_dir, kind="dir"),
           "rounds": _num("rounds", raw.get("rounds", DEFAULTS["rounds"]), lo=1, integer=True)}
    cfg["collect"] = collect_section(raw["collect"], base_dir)
    cfg["export"] = export_section(raw.get("export") or {}, base_dir)
    cfg["train"] = train_section(raw["train"], base_dir)
    cfg["train_config"] = train_config(cfg["train"])
    cfg["evaluate"] = evaluate_section(raw["evaluate"], base_dir)
    if check_model:
        contract.check_model_file(cfg["model"], cfg["train_config"], "model")
    if check_data:
        contract.check_dataset(cfg["data"], cfg["train_config"], "data")
    return cfg


def collect_section(raw, base_dir):
    """collect: how (via generate | ros), the target worlds (world entries plus the collection's detector,
    default lidar), the camera, the sim time per world and round in ``chunks`` of at most chunk_s, at least 2
    chunks a round (one is held out). rtf and mb_per_sim_min are a ROS collection's: refused with generate."""
    c = _section("collect", raw)
    if c["via"] not in VIAS:
        _fail("collect.via", "expected one of %s, got %r" % (" | ".join(VIAS), c["via"]))
    if c["camera"] not in CAMERAS:
        _fail("collect.camera", "expected one of %s, got %r" % (" | ".join(CAMERAS), c["camera"]))
    if c["via"] == "generate":
        for k in sorted(set(raw) & set(ROS_ONLY)):
            _fail("collect.%s" % k, "only for collect.via ros: %s; drop it or set via: ros" % ROS_ONLY[k])
    for k in ("sim_time_s", "chunk_s", "rtf"):
        c[k] = _num("collect.%s" % k, c[k], lo=0, lo_open=True)
    c["jobs"] = _num("collect.jobs", c["jobs"], lo=1, integer=True)
    c["seed"] = _num("collect.seed", c["seed"], lo=0, integer=True)
    c["min_free_gb"] = _num("collect.min_free_gb", c["min_free_gb"], lo=0)
    c["mb_per_sim_min"] = _num("collect.mb_per_sim_min", c["mb_per_sim_min"], lo=0)
    if c["via"] == "ros" and c["chunk_s"] < MIN_CHUNK_S:
        _fail("collect.chunk_s", "must be >= %g s (collect_many counts a run complete within %g s), got %g"
              % (MIN_CHUNK_S, MIN_CHUNK_S, c["chunk_s"]))

    def target(where, w, entry):
        return dict(entry["source"], name=entry["name"],
                    detector=E.detector(where + ".detector", w.get("detector", "lidar"), LoopError))
    c["worlds"] = E.worlds("collect.worlds", c.get("worlds"), base_dir, each=target, extra_keys=("detector",),
                           error=LoopError)
    c["chunks"] = max(1, int(math.ceil(c["sim_time_s"] / c["chunk_s"] - 1e-9)))
    if c["chunks"] * len(c["worlds"]) < 2:
        _fail("collect.chunk_s", "a round must collect at least 2 chunks (one is held out, the rest trained "
              "on): sim_time_s %g / chunk_s %g gives %d" % (c["sim_time_s"], c["chunk_s"], c["chunks"]))
    return c


def export_section(raw, base_dir):
    """export: the export settings file (default: export's own defaults) and its jobs."""
    e = _section("export", raw)
    if e["settings"] is not None:
        e["settings"] = _path("export.settings", e["settings"], base_dir)
    e["jobs"] = _num("export.jobs", e["jobs"], lo=1, integer=True)
    return e


def train_section(raw, base_dir):
    """train: the config file(s) (a list is layered, later files win), overrides of train.yaml keys but
    holdout_bags (the loop sets it), the holdout fraction in (0, 1)."""
    t = _section("train", raw)
    if isinstance(t["config"], list):
        t["config"] = [_path("train.config[%d]" % i, p, base_dir) for i, p in enumerate(t["config"])]
    elif t["config"] is not None:
        t["config"] = _path("train.config", t["config"], base_dir)
    if not isinstance(t["overrides"], dict):
        _fail("train.overrides", "expected a mapping of train.yaml keys, got %r" % (t["overrides"],))
    if "holdout_bags" in t["overrides"]:
        _fail("train.overrides.holdout_bags", "set by the loop (the round's new bags; see holdout_fraction)")
    t["holdout_fraction"] = _num("train.holdout_fraction", t["holdout_fraction"], lo=0, lo_open=True)
    if t["holdout_fraction"] >= 1:
        _fail("train.holdout_fraction", "must be < 1, got %g" % t["holdout_fraction"])
    return t


def train_config(t):
    """The effective training config (badgr_learning's defaults, train.config, train.overrides)."""
    from badgr_learning.train import load_config
    try:
        return load_config(t["config"], dict(t["overrides"]))
    except (ValueError, OSError, yaml.YAMLError) as e:
        _fail("train.config" if t["config"] else "train.overrides", " ".join(str(e).split()))


def evaluate_section(raw, base_dir):
    """evaluate: the target experiment, the names of its badgr methods to run (default: all), the metric."""
    v = _section("evaluate", raw)
    if "experiment" not in v:
        _fail("evaluate.experiment", "missing")
    v["experiment"] = _path("evaluate.experiment", v["experiment"], base_dir)
    if v["metric"] not in METRICS:
        _fail("evaluate.metric", "expected one of %s, got %r" % (", ".join(METRICS), v["metric"]))
    if v["methods"] is not None and (not isinstance(v["methods"], list) or not v["methods"]
                                     or not all(isinstance(m, str) for m in v["methods"])):
        _fail("evaluate.methods", "expected a non-empty list of method names, got %r" % (v["methods"],))
    v["jobs"] = _num("evaluate.jobs", v["jobs"], lo=1, integer=True)
    v["methods"] = experiment_methods(v["experiment"], v["methods"])
    return v


def experiment_methods(exp_path, names):
    """The experiment's badgr methods the loop evaluates its models with (names, or all badgr ones); the
    experiment's method entries validated as the runner does (entries.methods)."""
    try:
        raw = S.read_yaml(exp_path)
        methods = E.methods("%s: methods" % exp_path, raw.get("methods") if isinstance(raw, dict) else None,
                            os.path.dirname(exp_path))
    except ExperimentError as e:
        _fail("evaluate.experiment", str(e))
    by_name = {m["name"]: m for m in methods}
    if names is None:
        badgr = [m["name"] for m in methods if m["policy"] == "badgr"]
        if not badgr:
            _fail("evaluate.experiment", "%s has no method with policy badgr to evaluate the models with"
                  % exp_path)
        return badgr
    for n in names:
        if n not in by_name:
            _fail("evaluate.methods", "%s is not a method of %s (methods: %s)"
                  % (n, exp_path, ", ".join(by_name)))
        if by_name[n]["policy"] != "badgr":
            _fail("evaluate.methods", "%s has policy %s: only badgr methods use the loop's model"
                  % (n, by_name[n]["policy"]))
    return list(names)


def check_experiment(cfg):
    """The target experiment validates as the runner would (needs the sourced workspace: rospkg)."""
    from badgr_eval import experiment as X
    try:
        X.load(cfg["evaluate"]["experiment"])
    except ExperimentError as e:
        _fail("evaluate.experiment", str(e))
