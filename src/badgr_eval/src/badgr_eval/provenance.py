"""Provenance: what made a result. One block per episode record (the code's git commit and whether the tree
was dirty, the experiment YAML's sha256, lockstep and latency, the CPU, the date, and the method's model
files' sha256 and planner overrides) and its merge over the records of a summary.

ROS-free: the caller resolves a method's model path (experiment.default_model for the shipped one).
"""
import datetime
import os
import re
import subprocess

from badgr_learning.fileio import sha256_file

#: policies that run a learned model (the others' model argument is not loaded)
LEARNED_POLICIES = ("badgr",)
#: the run-level keys of a block; "method" and "date_utc" are the episode's own
RUN_KEYS = ("git", "experiment_sha256", "lockstep", "latency_s", "cpu")
#: results folders, relative to the checkout's top: what runs write (`make experiments` publishes one
#: experiment's folder before the next starts), not code, so a change there does not make the tree dirty
RESULTS_PATHS = ("src/badgr_eval/experiments/results",)


def utc_now():
    """The current time as UTC ISO 8601 to the second ("2026-12-23T16:50:00Z")."""
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def _git(repo_dir, *args):
    return subprocess.run(["git", "-C", repo_dir] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, universal_newlines=True, timeout=30, check=True).stdout


def git_state(repo_dir=None):
    """{"commit", "dirty"} of the checkout holding ``repo_dir`` (default: this module's); dirty: a tracked
    file differs from the commit (untracked files do not count, as with `git describe --dirty`; nor do the
    results folders, RESULTS_PATHS). Outside a checkout (an installed package) or without git: both None
    and a "reason"."""
    repo_dir = repo_dir or os.path.dirname(os.path.abspath(__file__))
    try:
        commit = _git(repo_dir, "rev-parse", "HEAD").strip()
        dirty = bool(_git(repo_dir, "status", "--porcelain", "--untracked-files=no", "--", ":(top)",
                          *[":(top,exclude)%s" % p for p in RESULTS_PATHS]).strip())
    except (OSError, subprocess.SubprocessError) as e:
        return {"commit": None, "dirty": None,
                "reason": "unknown: not a git checkout (%s)" % type(e).__name__}
    return {"commit": commit, "dirty": dirty}


#: CPU flags under which badgr_planner's `precision: auto` runs the model in bf16 (its precision.cpp)
BF16_FLAGS = ("avx512_bf16", "amx_bf16")


def _has_bf16(flags):
    """Whether a CPU flags string (lscpu's Flags, /proc/cpuinfo's flags) holds one of BF16_FLAGS."""
    return any(f in flags.split() for f in BF16_FLAGS)


def parse_lscpu(text):
    """{"model", "cores", "bf16"} from `lscpu` output: its "Model name", its "CPU(s)" (logical CPUs) and
    whether its "Flags" hold BF16_FLAGS (None without a Flags line). bf16 matters for lockstep: the planner's
    default precision is bf16 there, fp32 elsewhere, and the two can end an episode differently."""
    fields = {}
    for line in text.splitlines():
        k, sep, v = line.partition(":")
        if sep:
            fields.setdefault(k.strip(), v.strip())
    cores = fields.get("CPU(s)", "")
    flags = fields.get("Flags")
    return {"model": fields.get("Model name"), "cores": int(cores) if cores.isdigit() else None,
            "bf16": None if flags is None else _has_bf16(flags)}


def cpu():
    """The machine's CPU model name, logical core count and bf16 (parse_lscpu; /proc/cpuinfo where lscpu is
    missing or says less)."""
    try:
        text = subprocess.run(["lscpu"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, timeout=30,
                              universal_newlines=True, env=dict(os.environ, LC_ALL="C"), check=True).stdout
        info = parse_lscpu(text)
    except (OSError, subprocess.SubprocessError):
        info = {"model": None, "cores": None, "bf16": None}
    if info["model"] is None or info["bf16"] is None:
        try:
            with open("/proc/cpuinfo") as f:
                text = f.read()
            m = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
            flags = re.search(r"^flags\s*:\s*(.+)$", text, re.M)
            if info["model"] is None:
                info["model"] = m.group(1).strip() if m else None
            if info["bf16"] is None and flags:
                info["bf16"] = _has_bf16(flags.group(1))
        except OSError:
            pass
    if info["cores"] is None:
        info["cores"] = os.cpu_count()
    return info


def model_files(model_path, label=None):
    """sha256 of a model.pt and of the model.json beside it (None where a file is missing); "model" is
    ``label`` where given (the shipped model: "default", not this machine's path to it)."""
    js = os.path.join(os.path.dirname(model_path), "model.json")
    return {"model": label or model_path,
            "model_sha256": sha256_file(model_path) if os.path.isfile(model_path) else None,
            "model_json_sha256": sha256_file(js) if os.path.isfile(js) else None}


def method_block(method, model_path, label=None):
    """A method's part: name, policy, planner overrides and, for a learned policy, its model files
    (``model_path``: the method's model or the shipped default, named ``label``); a baseline's model is
    None."""
    out = {"name": method["name"], "policy": method["policy"], "planner": dict(method.get("planner") or {})}
    if method["policy"] in LEARNED_POLICIES:
        out.update(model_files(model_path, label))
    else:
        out.update(model=None, model_sha256=None, model_json_sha256=None)
    return out


def run_block(exp, exp_path, repo_dir=None):
    """The run-level part of an experiment's provenance: git state, the YAML's sha256, lockstep and latency
    (the experiment's ``lockstep``, default false, and ``latency_s``, default None) and the CPU."""
    return {"git": git_state(repo_dir),
            "experiment_sha256": sha256_file(exp_path) if exp_path else None,
            "lockstep": bool(exp.get("lockstep", False)), "latency_s": exp.get("latency_s"), "cpu": cpu()}


def episode_block(run, method, date_utc=None):
    """One record's block: the run's keys, the method's block and the date (default now)."""
    out = {k: run[k] for k in RUN_KEYS}
    out["method"] = method
    out["date_utc"] = date_utc or utc_now()
    return out


def _one_or_mixed(values):
    """The value all give, else {"mixed": [each distinct value, in first-seen order]}."""
    distinct = []
    for v in values:
        if v not in distinct:
            distinct.append(v)
    return distinct[0] if len(distinct) == 1 else {"mixed": distinct}


def merge(records, date_utc=None):
    """A summary's block from its records' blocks: each run-level key and each method's block as the one
    value all records give (else {"mixed": [...]}), the first and last episode date, and how many records
    carry none (made before provenance was recorded)."""
    blocks = [r["provenance"] for r in records if isinstance(r.get("provenance"), dict)]
    out = {"date_utc": date_utc or utc_now(), "records_without_provenance": len(records) - len(blocks)}
    if not blocks:
        out.update({k: None for k in RUN_KEYS})
        out.update(methods={}, episodes_utc=None, reason="unknown: no record carries provenance")
        return out
    for k in RUN_KEYS:
        out[k] = _one_or_mixed([b.get(k) for b in blocks])
    names = []
    for b in blocks:
        if b["method"]["name"] not in names:
            names.append(b["method"]["name"])
    out["methods"] = {n: _one_or_mixed([b["method"] for b in blocks if b["method"]["name"] == n])
                      for n in names}
    dates = sorted(b["date_utc"] for b in blocks if b.get("date_utc"))
    out["episodes_utc"] = [dates[0], dates[-1]] if dates else None
    return out
