"""The self-improvement loop (paper, "Self-improvement"): collect -> export -> fine-tune -> evaluate -> keep.

`rosrun badgr_eval improve LOOP.yaml --out DIR` (schema: the package README). ROS-free: the loop and its
stage bookkeeping are plain Python; the real stages start the project's own tools (collect_many, export,
train as subprocesses or library calls, the experiment runner) and are imported lazily, so tests replace
them with small callables (``Loop(..., stages={...})``).

Layout of DIR:
    loop.yaml                          the loop as given (copied)
    round_00/evaluate.stage.json       the starting model on the target experiment ("before" of round 1)
    round_00/evaluate/                 its run directory (experiment.yaml, records/, summary.json)
    round_NN/collect.stage.json        one manifest per stage: status, inputs (+ their sha256), outputs
    round_NN/collect/                  plan.yaml, worlds/, one collect_many run per chunk (bags)
    round_NN/export.stage.json         export of every bag collected so far into DIR/dataset (only the new
                                       bags are exported: export skips a bag already exported with the same
                                       settings, and relabels all of them when the settings change)
    round_NN/train/                    data/ (links to the starting and the loop's dataset files),
                                       config.yaml,
                                       run/ (the train run: model.pt, metrics.json, checkpoints/), train.log
    round_NN/evaluate/                 the candidate on the target experiment
    round_NN/decide.stage.json         keep or reject, and why
    round_NN/report.json, report.md    data added, holdout metrics, success before / after
    dataset/                           the loop's exported dataset files (*.h5, manifest.json)
    summary.json, summary.md           every round, the final model

A stage whose manifest says done with the same inputs (checksums of files, hashes of configs) and whose
recorded output files are still there with the same checksums is skipped. A stage that was running when
the process died is run again with ``ctx.resume`` true and its work directory kept: collect_many collects
only what is missing, export skips what it exported, train continues from checkpoints/last.pt, the
runner skips recorded episodes. A stage whose inputs changed starts over in an empty work directory
(collection keeps its bags).
"""
import copy
import datetime
import glob
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

import yaml

from badgr_eval.experiment import ExperimentError, _number, read_yaml
from badgr_eval.procs import interrupt_group

EXIT_BAD_INPUT = 2
EXIT_REFUSED = 3

TOP_KEYS = {"name", "description", "model", "data", "rounds", "collect", "export", "train", "evaluate"}
COLLECT_KEYS = {"worlds", "sim_time_s", "chunk_s", "rtf", "jobs", "min_free_gb", "mb_per_sim_min", "seed"}
WORLD_KEYS = {"type", "seed", "world", "name", "detector"}
EXPORT_KEYS = {"settings", "jobs"}
TRAIN_KEYS = {"config", "overrides", "holdout_fraction"}
EVAL_KEYS = {"experiment", "methods", "metric", "jobs"}
DETECTORS = ("lidar", "imu", "both")
METRICS = ("success", "success_gt")
#: model.json keys that must agree with the training config (the planner's contract, badgr_learning README)
CONTRACT = ("image_height", "image_width", "horizon", "dt", "action_low", "action_high")

DEFAULTS = {
    "rounds": 1,
    "collect": {"sim_time_s": 3600.0,    # per target world and round [s of sim time]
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


class LoopError(ExperimentError):
    """A loop description that cannot be run; str() is one line naming the bad key (exit status 2)."""


class Refused(RuntimeError):
    """The loop refuses to go on (not enough disk space); exit status 3."""


class StageError(RuntimeError):
    """A stage failed (a tool exited non-zero); the message names the stage and its log."""


# --------------------------------------------------------------------------------------------------------
# checksums and manifests

def sha256_file(path, bufsize=1 << 20):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(bufsize), b""):
            h.update(block)
    return h.hexdigest()


def sha256_json(obj):
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)
                          .encode()).hexdigest()


def file_ref(path):
    """An input or output file: its absolute path and sha256 (checked before a stage is skipped)."""
    path = os.path.abspath(path)
    return {"path": path, "sha256": sha256_file(path)}


def write_json_atomic(path, obj):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = "%s.tmp-%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True, default=str)
        f.write("\n")
    os.replace(tmp, path)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _refs(obj):
    """Every {'path', 'sha256'} (or {'path', 'size'}) mapping inside obj."""
    if isinstance(obj, dict):
        if "path" in obj and ("sha256" in obj or "size" in obj) and isinstance(obj["path"], str):
            yield obj
        for v in obj.values():
            yield from _refs(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _refs(v)


def refs_intact(obj):
    """None if every file reference in obj still exists with its checksum / size, else the first problem."""
    for r in _refs(obj):
        if not os.path.isfile(r["path"]):
            return "%s is missing" % r["path"]
        if "size" in r and os.path.getsize(r["path"]) != r["size"]:
            return "%s changed size" % r["path"]
        if "sha256" in r and sha256_file(r["path"]) != r["sha256"]:
            return "%s changed (sha256)" % r["path"]
    return None


class StageContext:
    """What a stage callable gets: its inputs, its work directory, whether it resumes, a log function."""

    def __init__(self, key, inputs, work_dir, resume, log):
        self.key, self.inputs, self.work_dir, self.resume, self.log = key, inputs, work_dir, resume, log


class StageRunner:
    """Runs a stage unless its manifest says it is done with the same inputs; records its manifest."""

    def __init__(self, out_dir, log=None):
        self.out_dir = os.path.abspath(out_dir)
        self.log = log or (lambda msg: print("improve: %s" % msg, file=sys.stderr, flush=True))
        self.ran, self.skipped = [], []

    def manifest_path(self, key):
        return os.path.join(self.out_dir, key + ".stage.json")

    def manifest(self, key):
        return read_json(self.manifest_path(key))

    def run(self, key, inputs, fn, before=None, wipe_on_change=True, label=None):
        """Returns the stage's outputs (a JSON-able dict). ``before()`` runs only when the stage will run
        (the disk check of a collection round); ``fn(ctx)`` does the work."""
        label = label or key
        digest = sha256_json(inputs)
        work = os.path.join(self.out_dir, key)
        m = self.manifest(key)
        if m and m.get("status") == "done" and m.get("inputs_sha256") == digest:
            problem = refs_intact(m.get("outputs"))
            if problem is None:
                self.log("%s: done before, skipped" % label)
                self.skipped.append(key)
                return m["outputs"]
            self.log("%s: done before, but %s: running it again" % (label, problem))
            resume = True
        elif m and m.get("inputs_sha256") == digest:
            resume = True
            self.log("%s: was interrupted (started %s): resuming" % (label, m.get("started")))
        else:
            resume = False
            if m:
                self.log("%s: its inputs changed since the recorded run: starting over" % label)
                if wipe_on_change and os.path.isdir(work):
                    shutil.rmtree(work)
        if before is not None:
            before()
        os.makedirs(work, exist_ok=True)
        started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
        write_json_atomic(self.manifest_path(key), {"stage": key, "status": "running", "started": started,
                                                    "inputs": inputs, "inputs_sha256": digest})
        self.log("%s: %s" % (label, "resuming" if resume else "starting"))
        t0 = time.time()
        outputs = fn(StageContext(key, inputs, work, resume, self.log))
        wall = time.time() - t0
        write_json_atomic(self.manifest_path(key), {
            "stage": key, "status": "done", "started": started, "wall_s": round(wall, 1),
            "finished": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "inputs": inputs, "inputs_sha256": digest, "outputs": outputs})
        self.log("%s: done in %.1f s" % (label, wall))
        self.ran.append(key)
        return outputs


# --------------------------------------------------------------------------------------------------------
# the loop description

def _err(where, what):
    raise LoopError("%s: %s" % (where, what))


def _num(where, v, lo=None, integer=False, lo_open=False):
    return _number(where, v, lo=lo, integer=integer, lo_open=lo_open, error=LoopError)


def _mapping(where, v, allowed):
    if not isinstance(v, dict):
        _err(where, "expected a mapping, got %r" % (v,))
    for k in v:
        if k not in allowed:
            _err("%s.%s" % (where, k) if where else str(k),
                 "unknown key (known: %s)" % ", ".join(sorted(allowed)))
    return v


def _path(where, v, base_dir, must_exist=True, kind="file"):
    if not isinstance(v, str) or not v:
        _err(where, "expected a path, got %r" % (v,))
    p = os.path.abspath(os.path.join(base_dir, os.path.expanduser(v)))
    if must_exist and not (os.path.isfile(p) if kind == "file" else os.path.isdir(p)):
        _err(where, "no such %s: %s" % ("file" if kind == "file" else "directory", p))
    return p


def load(path, check_model=True, check_data=True, overrides=None):
    """Load and validate a loop YAML; raises LoopError naming the key. ``overrides``: top-level keys that
    replace the file's (the command line's --model / --data; relative paths against the working directory)."""
    raw = read_yaml(path, LoopError)
    if overrides and isinstance(raw, dict):
        raw = dict(raw, **{k: os.path.abspath(v) for k, v in overrides.items() if v is not None})
    name = os.path.splitext(os.path.basename(path))[0]
    return validate(raw, os.path.dirname(os.path.abspath(path)), name, check_model, check_data)


def validate(raw, base_dir=".", default_name="loop", check_model=True, check_data=True):
    _mapping("", raw if raw is not None else {}, TOP_KEYS)
    raw = raw or {}
    cfg = {"name": str(raw.get("name", default_name)), "description": raw.get("description", "")}
    for k in ("model", "data", "collect", "train", "evaluate"):
        if k not in raw:
            _err(k, "missing")
    cfg["model"] = _path("model", raw["model"], base_dir)
    cfg["data"] = _path("data", raw["data"], base_dir, kind="dir")
    cfg["rounds"] = _num("rounds", raw.get("rounds", DEFAULTS["rounds"]), lo=1, integer=True)

    c = dict(DEFAULTS["collect"], **_mapping("collect", raw["collect"], COLLECT_KEYS))
    for k in ("sim_time_s", "chunk_s", "rtf"):
        c[k] = _num("collect.%s" % k, c[k], lo=0, lo_open=True)
    c["jobs"] = _num("collect.jobs", c["jobs"], lo=1, integer=True)
    c["seed"] = _num("collect.seed", c["seed"], lo=0, integer=True)
    c["min_free_gb"] = _num("collect.min_free_gb", c["min_free_gb"], lo=0)
    c["mb_per_sim_min"] = _num("collect.mb_per_sim_min", c["mb_per_sim_min"], lo=0)
    if c["chunk_s"] < 30.0:
        _err("collect.chunk_s", "must be >= 30 s (collect_many counts a run complete within 30 s), got %g"
             % c["chunk_s"])
    worlds = c.get("worlds")
    if not isinstance(worlds, list) or not worlds:
        _err("collect.worlds", "expected a non-empty list of target worlds")
    c["worlds"] = []
    names = set()
    for i, w in enumerate(worlds):
        where = "collect.worlds[%d]" % i
        w = dict(_mapping(where, w, WORLD_KEYS))
        if ("type" in w) == ("world" in w):
            _err(where, "give exactly one of type (a world type and its seed) or world (a world YAML)")
        if "world" in w:
            w["world"] = _path(where + ".world", w["world"], base_dir)
            w.setdefault("name", os.path.splitext(os.path.basename(w["world"]))[0])
        else:
            w["seed"] = _num(where + ".seed", w.get("seed", 0), lo=0, integer=True)
            w.setdefault("name", "%s_%d" % (w["type"], w["seed"]))
        w.setdefault("detector", "lidar")
        if w["detector"] not in DETECTORS:
            _err(where + ".detector", "must be one of %s, got %r" % (", ".join(DETECTORS), w["detector"]))
        if w["name"] in names:
            _err(where + ".name", "duplicate world name %s" % w["name"])
        names.add(w["name"])
        c["worlds"].append(w)
    c["chunks"] = max(1, int(math.ceil(c["sim_time_s"] / c["chunk_s"] - 1e-9)))
    if c["chunks"] * len(c["worlds"]) < 2:
        _err("collect.chunk_s", "a round must collect at least 2 chunks (one is held out, the rest trained "
             "on): sim_time_s %g / chunk_s %g gives %d" % (c["sim_time_s"], c["chunk_s"], c["chunks"]))
    cfg["collect"] = c

    e = dict(DEFAULTS["export"], **_mapping("export", raw.get("export") or {}, EXPORT_KEYS))
    if e["settings"] is not None:
        e["settings"] = _path("export.settings", e["settings"], base_dir)
    e["jobs"] = _num("export.jobs", e["jobs"], lo=1, integer=True)
    cfg["export"] = e

    t = dict(DEFAULTS["train"], **_mapping("train", raw["train"], TRAIN_KEYS))
    if isinstance(t["config"], list):   # layered: later files win (train --config A --config B)
        t["config"] = [_path("train.config[%d]" % i, p, base_dir) for i, p in enumerate(t["config"])]
    elif t["config"] is not None:
        t["config"] = _path("train.config", t["config"], base_dir)
    if not isinstance(t["overrides"], dict):
        _err("train.overrides", "expected a mapping of train.yaml keys, got %r" % (t["overrides"],))
    if "holdout_bags" in t["overrides"]:
        _err("train.overrides.holdout_bags", "set by the loop (the round's new bags; see holdout_fraction)")
    t["holdout_fraction"] = _num("train.holdout_fraction", t["holdout_fraction"], lo=0, lo_open=True)
    if t["holdout_fraction"] >= 1:
        _err("train.holdout_fraction", "must be < 1, got %g" % t["holdout_fraction"])
    cfg["train"] = t
    cfg["train_config"] = train_config(t)

    v = dict(DEFAULTS["evaluate"], **_mapping("evaluate", raw["evaluate"], EVAL_KEYS))
    if "experiment" not in v:
        _err("evaluate.experiment", "missing")
    v["experiment"] = _path("evaluate.experiment", v["experiment"], base_dir)
    if v["metric"] not in METRICS:
        _err("evaluate.metric", "must be one of %s, got %r" % (", ".join(METRICS), v["metric"]))
    if v["methods"] is not None and (not isinstance(v["methods"], list) or not v["methods"]
                                     or not all(isinstance(m, str) for m in v["methods"])):
        _err("evaluate.methods", "expected a non-empty list of method names, got %r" % (v["methods"],))
    v["jobs"] = _num("evaluate.jobs", v["jobs"], lo=1, integer=True)
    v["methods"] = experiment_methods(v["experiment"], v["methods"])
    cfg["evaluate"] = v

    if check_model:
        check_model_file(cfg["model"], cfg["train_config"], "model")
    if check_data:
        check_dataset(cfg["data"], cfg["train_config"], "data")
    return cfg


def train_config(t):
    """The effective training config (badgr_learning's defaults, train.config, train.overrides)."""
    from badgr_learning.train import load_config
    try:
        return load_config(t["config"], dict(t["overrides"]))
    except (ValueError, OSError, yaml.YAMLError) as e:
        _err("train.config" if t["config"] else "train.overrides", " ".join(str(e).split()))


def experiment_methods(exp_path, names):
    """The experiment's badgr methods the loop evaluates its models with (names, or all badgr ones)."""
    try:
        with open(exp_path) as f:
            raw = yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError) as e:
        _err("evaluate.experiment", "cannot read %s: %s" % (exp_path, " ".join(str(e).split())))
    methods = raw.get("methods") if isinstance(raw, dict) else None
    if not isinstance(methods, list) or not methods:
        _err("evaluate.experiment", "%s has no methods" % exp_path)
    by_name = {}
    for m in methods:
        if isinstance(m, dict) and "policy" in m:
            by_name[str(m.get("name", m["policy"]))] = m
    badgr = [n for n, m in by_name.items() if m["policy"] == "badgr"]
    if names is None:
        if not badgr:
            _err("evaluate.experiment", "%s has no method with policy badgr to evaluate the models with"
                 % exp_path)
        return badgr
    for n in names:
        if n not in by_name:
            _err("evaluate.methods", "%s is not a method of %s (methods: %s)"
                 % (n, exp_path, ", ".join(by_name)))
        if by_name[n]["policy"] != "badgr":
            _err("evaluate.methods", "%s has policy %s: only badgr methods use the loop's model"
                 % (n, by_name[n]["policy"]))
    return list(names)


def check_model_file(model, tcfg, key):
    """model.pt, model_state.pt beside it (what `train --init` reads) and a model.json that agrees with the
    training config on the contract keys."""
    if not model.endswith(".pt"):
        _err(key, "expected a model.pt, got %s" % model)
    d = os.path.dirname(model)
    if not os.path.isfile(os.path.join(d, "model_state.pt")):
        _err(key, "no model_state.pt beside %s (train --init needs the weights)" % model)
    meta = read_json(os.path.join(d, "model.json"))
    if meta is None:
        _err(key, "no readable model.json beside %s" % model)
    for k in CONTRACT:
        want = tcfg[k]
        got = meta.get(k)
        if isinstance(want, (list, tuple)):
            ok = isinstance(got, list) and len(got) == len(want) and \
                all(abs(float(a) - float(b)) < 1e-9 for a, b in zip(got, want))
        else:
            ok = got is not None and abs(float(got) - float(want)) < 1e-9
        if not ok:
            _err(key, "model.json %s is %r, the training config has %r (the model cannot be fine-tuned "
                 "with it)" % (k, got, want))


def check_dataset(data, tcfg, key):
    """An export output directory: manifest.json with steps, dataset files matching the config."""
    man = read_json(os.path.join(data, "manifest.json"))
    if man is None or man.get("format") != "badgr-dataset-manifest":
        _err(key, "%s has no dataset manifest.json (not an export output directory)" % data)
    if not man.get("total_steps"):
        _err(key, "the dataset %s is empty (0 steps)" % data)
    import h5py
    for entry in man.get("files", []):
        p = os.path.join(data, entry["file"])
        if not os.path.isfile(p):
            _err(key, "%s is listed in %s/manifest.json but missing" % (entry["file"], data))
        if entry.get("steps"):
            with h5py.File(p, "r") as f:
                dt = float(f.attrs["dt"])
                shape = tuple(f["image"].shape[1:3])
            if abs(dt - tcfg["dt"]) > 1e-9 or shape != (tcfg["image_height"], tcfg["image_width"]):
                _err(key, "%s: dt %g s, images %s; the training config has dt %g s, %dx%d"
                     % (entry["file"], dt, shape, tcfg["dt"], tcfg["image_height"], tcfg["image_width"]))


def collect_plan(cfg, rnd):
    """collect_many's runs for round rnd: every target world split into chunks of at most chunk_s.
    Seeds (random walk, sensor noise): collect.seed + 1000 * round + chunk index over all worlds."""
    c = cfg["collect"]
    dur = c["sim_time_s"] / c["chunks"]
    runs = []
    k = 0
    for w in c["worlds"]:
        for j in range(c["chunks"]):
            runs.append({"name": "r%02d_%s_c%02d" % (rnd, w["name"], j), "world_name": w["name"],
                         "seed": int(c["seed"] + 1000 * rnd + k), "detector": w["detector"],
                         "duration": round(dur, 3), "rtf": c["rtf"],
                         "world_spec": w.get("world") or {"type": w["type"], "seed": w["seed"]}})
            k += 1
    return runs


def pick_holdout(new_files, fraction):
    """The new place's holdout: the last max(1, round(fraction * n)) of the round's non-empty files in name
    order, leaving at least one to train on when there are two or more."""
    names = sorted(new_files)
    if not names:
        return []
    k = max(1, int(round(fraction * len(names))))
    if len(names) >= 2:
        k = min(k, len(names) - 1)
    return names[-k:]


def success_of(ev, methods, metric):
    """(successes, episodes, errors) over the evaluated methods of an evaluate stage's outputs."""
    s = n = err = 0
    for m in methods:
        row = ev["methods"].get(m) or {}
        s += int(row.get(metric, 0))
        n += int(row.get("n", 0))
        err += int(row.get("error", 0))
    return s, n, err


def decide(current, candidate, methods, metric):
    """Keep the candidate if its success is not worse than the current model's on the same episodes."""
    cs, cn, ce = success_of(current["eval"], methods, metric)
    ns, nn, ne = success_of(candidate["eval"], methods, metric)
    what = "%s %d/%d (candidate) vs %d/%d (current: %s)" % (metric, ns, nn, cs, cn, current["label"])
    if nn == 0:
        return False, "rejected: the candidate's evaluation has no episodes"
    if ne > ce:
        return False, "rejected: %d episodes of the candidate ended in error (current: %d); %s" \
            % (ne, ce, what)
    rate_new, rate_cur = ns / nn, (cs / cn if cn else 0.0)
    if rate_new >= rate_cur - 1e-12:
        return True, "kept: not worse, %s" % what
    return False, "rejected: worse, %s" % what


# --------------------------------------------------------------------------------------------------------
# the loop

class Loop:
    def __init__(self, cfg, out_dir, stages=None, log=None, loop_path=None, disk_usage=shutil.disk_usage):
        self.cfg = cfg
        self.out_dir = os.path.abspath(out_dir)
        self.stages = dict(REAL_STAGES, **(stages or {}))
        self.runner = StageRunner(self.out_dir, log)
        self.log = self.runner.log
        self.loop_path = loop_path
        self.disk_usage = disk_usage

    def path(self, *p):
        return os.path.join(self.out_dir, *p)

    def experiment_input(self):
        v = self.cfg["evaluate"]
        return {"experiment": file_ref(v["experiment"]), "methods": v["methods"]}

    def check_disk(self, rnd):
        c = self.cfg["collect"]
        need_gb = c["mb_per_sim_min"] * c["sim_time_s"] / 60.0 * len(c["worlds"]) / 1024.0
        os.makedirs(self.out_dir, exist_ok=True)
        free_gb = self.disk_usage(self.out_dir).free / 1024.0 ** 3
        if free_gb < c["min_free_gb"] + need_gb:
            raise Refused("round %d: %.1f GB free in %s, below collect.min_free_gb %.1f GB + %.1f GB for "
                          "this "
                          "round's bags (collect.mb_per_sim_min x sim time): free some space or lower "
                          "collect.min_free_gb" % (rnd, free_gb, self.out_dir, c["min_free_gb"], need_gb))
        self.log("round %d: disk: %.1f GB free, this round needs about %.1f GB (+ %.1f GB kept free)"
                 % (rnd, free_gb, need_gb, c["min_free_gb"]))

    def run(self):
        cfg = self.cfg
        os.makedirs(self.out_dir, exist_ok=True)
        if self.loop_path:
            dst = self.path("loop.yaml")
            with open(self.loop_path) as f:
                text = f.read()
            if not os.path.exists(dst) or open(dst).read() != text:
                with open(dst, "w") as f:
                    f.write(text)
        methods, metric, R = cfg["evaluate"]["methods"], cfg["evaluate"]["metric"], cfg["rounds"]
        model0 = file_ref(cfg["model"])
        ev0 = self.runner.run("round_00/evaluate", {"model": model0, **self.experiment_input()},
                              lambda ctx: self.stages["evaluate"](self, 0, ctx),
                              label="round 0/%d: evaluate the starting model" % R)
        current = {"model": model0, "eval": ev0, "round": 0, "label": "the starting model"}
        data0 = {"dir": cfg["data"], "manifest": file_ref(os.path.join(cfg["data"], "manifest.json"))}
        rounds = []
        collected = []
        for r in range(1, R + 1):
            rk = "round_%02d" % r
            tag = "round %d/%d: " % (r, R)
            plan = collect_plan(cfg, r)
            col = self.runner.run(rk + "/collect", {"plan": plan},
                                  lambda ctx: self.stages["collect"](self, r, ctx),
                                  before=lambda: self.check_disk(r), wipe_on_change=False,
                                  label=tag + "collect")
            collected.append({"round": r, "bags": col["bags"]})
            settings = cfg["export"]["settings"]
            exp = self.runner.run(rk + "/export", {
                "bags": collected, "settings": file_ref(settings) if settings else None,
                "dataset_dir": self.path("dataset")},
                lambda ctx: self.stages["export"](self, r, ctx), wipe_on_change=False, label=tag + "export")
            new = [f["file"] for f in exp["files"] if f["round"] == r and f["steps"] > 0]
            if not new:
                raise StageError("%sexport: the round's bags hold no usable step (see %s)"
                                 % (tag, self.path(rk, "collect")))
            holdout = pick_holdout(new, cfg["train"]["holdout_fraction"])
            if len(new) == 1:
                self.log("%sonly one new dataset file with steps: it is the holdout; nothing new is "
                         "trained on "
                         "(collect more chunks: collect.sim_time_s / collect.chunk_s)" % tag)
            tcfg = dict(copy.deepcopy(cfg["train_config"]),
                        holdout_bags=[os.path.splitext(h)[0] for h in holdout])
            tr = self.runner.run(rk + "/train", {
                "init": current["model"], "data": data0,
                "loop_files": [{k: f[k] for k in ("file", "source_sha256", "settings_sha256")}
                               for f in exp["files"] if f["steps"] > 0],
                "dataset_dir": self.path("dataset"), "config": tcfg},
                lambda ctx: self.stages["train"](self, r, ctx), label=tag + "train")
            ev = self.runner.run(rk + "/evaluate", {"model": tr["model"], **self.experiment_input()},
                                 lambda ctx: self.stages["evaluate"](self, r, ctx), label=tag + "evaluate")
            candidate = {"model": tr["model"], "eval": ev, "round": r, "label": "round %d's model" % r}
            dec = self.runner.run(rk + "/decide", {"current": current, "candidate": candidate,
                                                   "methods": methods, "metric": metric},
                                  lambda ctx: self.decide_stage(r, ctx, col, exp, tr, holdout),
                                  label=tag + "decide")
            self.log("%s%s" % (tag, dec["reason"]))
            rounds.append(dec["report"])
            if dec["kept"]:
                current = candidate
        summary = self.write_summary(rounds, current)
        return summary

    def decide_stage(self, r, ctx, col, exp, tr, holdout):
        cur, cand = ctx.inputs["current"], ctx.inputs["candidate"]
        methods, metric = ctx.inputs["methods"], ctx.inputs["metric"]
        kept, reason = decide(cur, cand, methods, metric)
        new = [f for f in exp["files"] if f["round"] == r]
        before, after = success_of(cur["eval"], methods, metric), success_of(cand["eval"], methods, metric)
        report = {
            "round": r, "kept": kept, "reason": reason, "metric": metric, "methods": methods,
            "data_added": {"bags": len(col["bags"]), "sim_time_s": col.get("sim_time_s"),
                           "files": len(new), "steps": sum(f["steps"] for f in new),
                           "collisions": sum(f.get("collisions", 0) for f in new),
                           "holdout_files": holdout},
            "holdout": tr.get("metrics", {}),
            "success_before": {"model": cur["model"]["path"], "from_round": cur["round"],
                               "successes": before[0],
                               "episodes": before[1], "errors": before[2]},
            "success_after": {"model": cand["model"]["path"], "successes": after[0], "episodes": after[1],
                              "errors": after[2]},
            "model_after_round": (cand if kept else cur)["model"]["path"],
        }
        write_json_atomic(self.path("round_%02d" % r, "report.json"), report)
        with open(self.path("round_%02d" % r, "report.md"), "w") as f:
            f.write(report_md(report))
        return {"kept": kept, "reason": reason, "report": report,
                "report_file": file_ref(self.path("round_%02d" % r, "report.json"))}

    def write_summary(self, rounds, current):
        s = {"name": self.cfg["name"], "rounds": rounds, "final_model": current["model"]["path"],
             "final_model_round": current["round"], "metric": self.cfg["evaluate"]["metric"],
             "methods": self.cfg["evaluate"]["methods"],
             "starting_success": list(success_of(read_json(self.runner.manifest_path("round_00/evaluate"))
                                                 ["outputs"], self.cfg["evaluate"]["methods"],
                                                 self.cfg["evaluate"]["metric"])),
             "stages_run": list(self.runner.ran), "stages_skipped": list(self.runner.skipped)}
        write_json_atomic(self.path("summary.json"), s)
        with open(self.path("summary.md"), "w") as f:
            f.write(summary_md(s))
        self.log("summary: %s (final model: %s)" % (self.path("summary.md"), s["final_model"]))
        return s


def _fmt(v, spec="%.3f"):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else spec % v


def report_md(r):
    h = r["holdout"] or {}
    col, bumpy, pos = h.get("collision") or {}, h.get("bumpy") or {}, h.get("position") or {}
    d = r["data_added"]
    b, a = r["success_before"], r["success_after"]
    lines = [
        "# Round %d: %s" % (r["round"], "kept" if r["kept"] else "rejected"), "",
        r["reason"], "",
        "| data added | |", "|---|---|",
        "| bags | %d (%s s of sim time) |" % (d["bags"], _fmt(d["sim_time_s"], "%.0f")),
        "| dataset files, steps, collisions | %d, %d, %d |" % (d["files"], d["steps"], d["collisions"]),
        "| holdout (the new place) | %s |" % ", ".join(d["holdout_files"]), "",
        "| holdout metric | value |", "|---|---|",
        "| loss | %s |" % _fmt(h.get("loss")),
        "| collision AUC (accuracy, constant) | %s (%s, %s) |" % (
            _fmt(col.get("auc")), _fmt(col.get("accuracy")), _fmt(col.get("constant_accuracy"))),
        "| bumpy AUC (accuracy, constant) | %s (%s, %s) |" % (
            _fmt(bumpy.get("auc")), _fmt(bumpy.get("accuracy")), _fmt(bumpy.get("constant_accuracy"))),
        "| position mean error, dead reckoning [m] | %s, %s |" % (
            _fmt(pos.get("mean_error_m")), _fmt(pos.get("dead_reckoning_mean_error_m"))), "",
        "| %s (%s) | successes | episodes | errors | model |" % (r["metric"], ", ".join(r["methods"])),
        "|---|---|---|---|---|",
        "| before | %d | %d | %d | %s |" % (b["successes"], b["episodes"], b["errors"], b["model"]),
        "| after | %d | %d | %d | %s |" % (a["successes"], a["episodes"], a["errors"], a["model"]), "",
    ]
    return "\n".join(lines)


def summary_md(s):
    lines = ["# Self-improvement loop: %s" % s["name"], "",
             "Starting model: %s %d/%d." % (s["metric"], s["starting_success"][0], s["starting_success"][1]),
             "",
             "| round | new steps | collisions | holdout loss | collision AUC | %s before | after | "
             "decision |"
             % s["metric"], "|---|---|---|---|---|---|---|---|"]
    for r in s["rounds"]:
        h = r["holdout"] or {}
        lines.append("| %d | %d | %d | %s | %s | %d/%d | %d/%d | %s |" % (
            r["round"], r["data_added"]["steps"], r["data_added"]["collisions"], _fmt(h.get("loss")),
            _fmt((h.get("collision") or {}).get("auc")), r["success_before"]["successes"],
            r["success_before"]["episodes"], r["success_after"]["successes"], r["success_after"]["episodes"],
            "kept" if r["kept"] else "rejected"))
    lines += ["", "Final model (round %d): %s" % (s["final_model_round"], s["final_model"]), ""]
    return "\n".join(lines)


# --------------------------------------------------------------------------------------------------------
# the real stages (each: fn(loop, round, ctx) -> outputs)

def _die_with_parent():
    """In the child before exec: SIGINT when the loop's process dies, even by kill -9 (Linux prctl
    PR_SET_PDEATHSIG), so a tool is never left running beside the resumed loop; elsewhere a no-op."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGINT), 0, 0, 0)   # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _still_running(pid_path):
    """The pid in pid_path if that process is still alive (a tool of an earlier, killed loop)."""
    try:
        with open(pid_path) as f:
            pid = int(f.read().split()[0])
        import psutil
        alive = psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
        return pid if alive else None
    except (OSError, ValueError, IndexError, ImportError):
        return None
    except Exception:   # noqa: BLE001 - psutil.NoSuchProcess etc.: gone
        return None


def _run_logged(cmd, log_path, log, prefix, echo=True, env=None):
    """Run a command, its output to log_path (and, line by line, to log); on an interrupt the child gets
    SIGINT (collect_many and train close their files) and is waited for."""
    pid_path = log_path + ".pid"
    old = _still_running(pid_path)
    if old:
        raise StageError("%s is still running from an earlier run of the loop (pid %d; log %s): wait for it "
                         "to end or stop it (kill -INT %d), then rerun"
                         % (cmd[1] if len(cmd) > 1 else cmd[0], old, log_path, old))
    with open(log_path, "a") as lf:
        lf.write("$ %s\n" % " ".join(cmd))
        lf.flush()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             env=env, text=True, bufsize=1, start_new_session=True,
                             preexec_fn=_die_with_parent)
        with open(pid_path, "w") as f:
            f.write("%d\n" % p.pid)
        try:
            for line in p.stdout:
                lf.write(line)
                lf.flush()
                if echo and line.strip() and "\r" not in line:
                    log("%s%s" % (prefix, line.rstrip()))
            return p.wait()
        except BaseException:
            interrupt_group(p, sigint_wait_s=60.0)
            raise
        finally:
            if p.poll() is not None and os.path.exists(pid_path):
                os.remove(pid_path)


def _bags_of(run_dir):
    return [{"path": os.path.abspath(b), "size": os.path.getsize(b)}
            for b in sorted(glob.glob(os.path.join(run_dir, "*.bag")))]


def collect_stage(loop, rnd, ctx):
    """collect_many on the round's plan (resumable by itself), each world saved once as a YAML."""
    from badgr_sim import world as W
    import rospkg
    work = ctx.work_dir
    os.makedirs(os.path.join(work, "worlds"), exist_ok=True)
    runs = []
    for run in ctx.inputs["plan"]:
        spec = run["world_spec"]
        wpath = os.path.join(work, "worlds", "%s.yaml" % run["world_name"])
        if not os.path.exists(wpath):
            world = W.load(spec) if isinstance(spec, str) else W.generate(spec["type"], spec["seed"])
            W.save(world, wpath + ".tmp")
            os.replace(wpath + ".tmp", wpath)
        # a world YAML: collect_many's seed then varies only the random walk and the sensor noise
        runs.append({k: run[k] for k in ("name", "seed", "detector", "duration", "rtf")})
        runs[-1]["world"] = wpath
    plan_path = os.path.join(work, "plan.yaml")
    with open(plan_path, "w") as f:
        yaml.safe_dump({"runs": runs}, f, sort_keys=False)
    script = os.path.join(rospkg.RosPack().get_path("badgr_learning"), "scripts", "collect_many")
    cmd = [sys.executable, script, plan_path, "--data-dir", work, "--jobs", str(loop.cfg["collect"]["jobs"])]
    rc = _run_logged(cmd, os.path.join(work, "collect_many.log"), ctx.log, "collect: ")
    if rc != 0:
        raise StageError("collect: collect_many exited with status %d (log: %s)"
                         % (rc, os.path.join(work, "collect_many.log")))
    bags, sim_s = [], 0.0
    for run in runs:
        rd = os.path.join(work, run["name"])
        done = read_json(os.path.join(rd, "COMPLETE")) or {}
        sim_s += float(done.get("sim_s", 0.0))
        bags += _bags_of(rd)
    return {"bags": bags, "sim_time_s": round(sim_s, 1), "plan": file_ref(plan_path)}


def export_stage(loop, rnd, ctx):
    """Export every bag collected so far into DIR/dataset: export skips those already exported with the same
    settings (so only the new bags are exported) and relabels all when the settings changed."""
    from badgr_learning import export as E
    out = ctx.inputs["dataset_dir"]
    settings = loop.cfg["export"]["settings"]
    s, _ = E.load_settings(settings) if settings else (E.ExportSettings(), None)
    round_of = {}
    paths = []
    for entry in ctx.inputs["bags"]:
        for b in entry["bags"]:
            round_of[os.path.splitext(os.path.basename(b["path"]))[0]] = entry["round"]
            paths.append(b["path"])
    res = E.export(paths, out, s, jobs=loop.cfg["export"]["jobs"], progress=False)
    for r in res["failed"]:
        ctx.log("export: FAILED (left out): %s" % r["error"])
    ctx.log("export: %d exported, %d already exported, %d failed; %d steps in %s"
            % (len(res["exported"]), len(res["skipped"]), len(res["failed"]), res["manifest"]["total_steps"],
               out))
    files = []
    for f in res["manifest"]["files"]:
        stem = os.path.splitext(f["file"])[0]
        if stem in round_of:
            files.append({"file": f["file"], "round": round_of[stem], "steps": f["steps"],
                          "collisions": f["stats"].get("collisions", 0), "source_sha256": f["source_sha256"],
                          "settings_sha256": f["settings_sha256"]})
    return {"files": files, "failed": [r["error"] for r in res["failed"]],
            "manifest": file_ref(os.path.join(out, "manifest.json"))}


def build_train_data(data_dir, old_dir, loop_dir, loop_files):
    """data_dir: links to the starting dataset's files and the loop's, plus their manifest.json."""
    from badgr_learning.export import write_manifest
    if os.path.isdir(data_dir):
        shutil.rmtree(data_dir)
    os.makedirs(data_dir)
    srcs = sorted(glob.glob(os.path.join(old_dir, "*.h5"))) + [os.path.join(loop_dir, f) for f in loop_files]
    for src in srcs:
        dst = os.path.join(data_dir, os.path.basename(src))
        if os.path.lexists(dst):
            raise StageError("train: two dataset files are named %s (%s): rename one"
                             % (os.path.basename(src), src))
        os.symlink(os.path.abspath(src), dst)
    return write_manifest(data_dir)


def train_stage(loop, rnd, ctx):
    """train --init <current model> on the starting data + the loop's data, holdout = the round's new bags;
    a resumed stage continues from checkpoints/last.pt."""
    inp = ctx.inputs
    work = ctx.work_dir
    run_dir = os.path.join(work, "run")
    data_dir = os.path.join(work, "data")
    build_train_data(data_dir, inp["data"]["dir"], inp["dataset_dir"], [f["file"] for f in inp["loop_files"]])
    cfg_path = os.path.join(work, "config.yaml")
    with open(cfg_path, "w") as f:
        yaml.safe_dump(inp["config"], f, sort_keys=True)
    resume = ctx.resume and os.path.isfile(os.path.join(run_dir, "checkpoints", "last.pt"))
    if not resume and os.path.isdir(run_dir):
        shutil.rmtree(run_dir)
    cmd = [sys.executable, "-c",
           "import sys; from badgr_learning.train import main; sys.exit(main(sys.argv[1:]))",
           "--data", data_dir, "--out", run_dir, "--config", cfg_path]
    cmd += ["--resume"] if resume else ["--init", inp["init"]["path"]]
    ctx.log("train: %s %d steps from %s (log: %s)" % (
        "resuming" if resume else "fine-tuning", inp["config"]["steps"], inp["init"]["path"],
        os.path.join(work, "train.log")))
    rc = _run_logged(cmd, os.path.join(work, "train.log"), ctx.log, "train: ", echo=False)
    if rc != 0:
        raise StageError("train: exited with status %d (log: %s)" % (rc, os.path.join(work, "train.log")))
    metrics = read_json(os.path.join(run_dir, "metrics.json")) or {}
    return {"model": file_ref(os.path.join(run_dir, "model.pt")),
            "model_state": file_ref(os.path.join(run_dir, "model_state.pt")),
            "metrics": {k: metrics.get(k) for k in ("loss", "collision", "bumpy", "position", "step",
                                                    "split", "holdout_files", "train_files")}}


def experiment_for(exp_path, model, methods):
    """The target experiment with only ``methods`` (badgr ones), each using ``model``; world YAMLs and
    other relative paths made absolute so the copy can live anywhere."""
    with open(exp_path) as f:
        raw = yaml.safe_load(f)
    base = os.path.dirname(os.path.abspath(exp_path))
    raw = copy.deepcopy(raw)
    raw["name"] = str(raw.get("name", os.path.splitext(os.path.basename(exp_path))[0]))
    for w in raw.get("worlds", []):
        if isinstance(w, dict) and isinstance(w.get("world"), str):
            w["world"] = os.path.join(base, os.path.expanduser(w["world"]))
    out = []
    for m in raw["methods"]:
        if str(m.get("name", m.get("policy"))) in methods:
            m = dict(m, model=os.path.abspath(model))
            m.setdefault("name", m["policy"])
            out.append(m)
    raw["methods"] = out
    return raw


def evaluate_stage(loop, rnd, ctx):
    """The experiment runner on the target experiment with the stage's model (resumes recorded episodes)."""
    from badgr_eval import runner
    v = loop.cfg["evaluate"]
    exp = experiment_for(v["experiment"], ctx.inputs["model"]["path"], v["methods"])
    path = os.path.join(ctx.work_dir, "experiment.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(exp, f, sort_keys=False)
    runner.run_experiment(path, ctx.work_dir, jobs=v["jobs"], progress=sys.stderr.isatty())
    summary = read_json(os.path.join(ctx.work_dir, "summary.json"))
    if not summary:
        raise StageError("evaluate: no summary.json in %s" % ctx.work_dir)
    keys = ("n", "success", "success_gt", "collision", "trapped", "timeout", "error")
    return {"methods": {m: {k: (summary["methods"].get(m) or {}).get(k, 0) for k in keys}
                        for m in v["methods"]},
            "summary": file_ref(os.path.join(ctx.work_dir, "summary.json")), "dir": ctx.work_dir}


REAL_STAGES = {"collect": collect_stage, "export": export_stage, "train": train_stage,
               "evaluate": evaluate_stage}


def check_experiment(cfg):
    """The target experiment validates as the runner would (needs the sourced workspace: rospkg)."""
    from badgr_eval import experiment as X
    try:
        X.load(cfg["evaluate"]["experiment"])
    except ExperimentError as e:
        _err("evaluate.experiment", str(e))


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(prog="rosrun badgr_eval improve",
                                 description="The self-improvement loop: rounds of collect -> export -> "
                                 "fine-tune -> evaluate -> keep the model if not worse. Resumable: a rerun "
                                 "skips finished stages and resumes the one that was interrupted.")
    ap.add_argument("loop", help="loop YAML (schema: the badgr_eval README)")
    ap.add_argument("--out", required=True, help="output directory (a rerun resumes)")
    ap.add_argument("--data", default=None, help="the starting dataset (an export output directory): "
                    "replaces the YAML's data")
    ap.add_argument("--model", default=None, help="the starting model.pt: replaces the YAML's model")
    ap.add_argument("--check", action="store_true", help="validate the loop, list the stages and their "
                    "state, "
                    "exit")
    args = ap.parse_args(argv)
    try:
        cfg = load(args.loop, overrides={"data": args.data, "model": args.model})
        check_experiment(cfg)
    except LoopError as e:
        print("badgr_eval improve: error: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.check:
        sr = StageRunner(args.out)
        keys = ["round_00/evaluate"] + ["round_%02d/%s" % (r, s) for r in range(1, cfg["rounds"] + 1)
                                        for s in ("collect", "export", "train", "evaluate", "decide")]
        for k in keys:
            m = sr.manifest(k)
            print("%-20s %s" % (k, m["status"] if m else "to do"))
        print("%s: valid; %d rounds, %d collection chunks of %.0f s per round"
              % (args.loop, cfg["rounds"], cfg["collect"]["chunks"] * len(cfg["collect"]["worlds"]),
                 cfg["collect"]["sim_time_s"] / cfg["collect"]["chunks"]), file=sys.stderr)
        return 0

    def on_term(signum, frame):
        raise KeyboardInterrupt    # the running tool gets SIGINT and closes its files (see _run_logged)
    signal.signal(signal.SIGTERM, on_term)
    try:
        Loop(cfg, args.out, loop_path=args.loop).run()
    except Refused as e:
        print("badgr_eval improve: refused: %s" % e, file=sys.stderr)
        return EXIT_REFUSED
    except StageError as e:
        print("badgr_eval improve: error: %s" % e, file=sys.stderr)
        return 1
    except ExperimentError as e:      # the runner refusing the evaluation's experiment
        print("badgr_eval improve: error: evaluate.experiment: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("badgr_eval improve: interrupted; rerun the same command to resume", file=sys.stderr)
        return 130
    return 0
