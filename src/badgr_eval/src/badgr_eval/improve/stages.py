"""The improve loop's four real stages, each ``fn(loop, round, ctx) -> outputs`` (a JSON-able dict whose
file references the stage engine checks): collect (badgr_learning's generate as a subprocess, or
collect_many with collect.via ros), export (generate's files passed through, or badgr_learning.export of the
bags), train (`train --init` / `--resume` as a subprocess) and evaluate (the experiment runner). Imported
lazily by the loop; tests replace them with small callables."""
import copy
import glob
import os
import shutil
import sys

import yaml

from badgr_eval import entries as E
from badgr_eval import procs
from badgr_eval import schema as S
from badgr_eval.improve.errors import StageError
from badgr_learning.fileio import read_json
from badgr_learning.stage_engine import file_ref


def _run_tool(stage, name, cmd, log_path, ctx, echo=True):
    """Run a tool through procs.run_logged; a failure (or a copy of it still running from a killed loop) is
    a StageError naming the stage and the log."""
    try:
        rc = procs.run_logged(cmd, log_path, ctx.log, stage + ": ", echo=echo, name=name)
    except procs.StillRunning as e:
        raise StageError("%s: %s" % (stage, e))
    if rc != 0:
        raise StageError("%s: %s exited with status %d (log: %s)" % (stage, name, rc, log_path))


def _bags_of(run_dir):
    return [{"path": os.path.abspath(b), "size": os.path.getsize(b)}
            for b in sorted(glob.glob(os.path.join(run_dir, "*.bag")))]


def collect_stage(loop, rnd, ctx):
    """The round's collection: generate (default) or collect_many (collect.via ros)."""
    if loop.cfg["collect"]["via"] == "generate":
        return generate_collect(loop, rnd, ctx)
    return ros_collect(loop, rnd, ctx)


def generate_plan(cfg, runs):
    """generate's plan of the round's runs (loop.collect_plan): one entry per chunk, named as the chunk,
    with its own random-walk / noise seed in the entry's world (type + world_seed, or its world YAML); the
    loop's camera; the loop's export settings file as the plan's export overrides."""
    settings = cfg["export"]["settings"]
    export = S.read_yaml(settings, StageError) if settings else {}
    if not isinstance(export, dict):
        raise StageError("collect: export.settings %s: expected a mapping of export settings" % settings)
    worlds = []
    for run in runs:
        spec = run["world_spec"]
        e = {"name": run["name"], "seed": run["seed"], "detector": run["detector"],
             "duration_s": run["duration"]}
        if isinstance(spec, str):
            e["world_file"] = spec
        else:
            e.update(world=spec["type"], world_seed=spec["seed"])
        worlds.append(e)
    return {"camera": cfg["collect"]["camera"], "worlds": worlds, "export": export or {}}


def generate_collect(loop, rnd, ctx):
    """generate on the round's plan (resumable by itself: a finished run is skipped) straight into the
    loop's dataset folder; no bags. Outputs: the round's files (file references), their sim time, the plan."""
    from badgr_learning.generate import manifest as M
    out = ctx.inputs["dataset_dir"]
    os.makedirs(out, exist_ok=True)
    plan_path = os.path.join(ctx.work_dir, "plan.yaml")
    with open(plan_path, "w") as f:
        yaml.safe_dump(generate_plan(loop.cfg, ctx.inputs["plan"]), f, sort_keys=False)
    cmd = [sys.executable, "-c",
           "import sys; from badgr_learning.generate.cli import main; sys.exit(main(sys.argv[1:]))",
           plan_path, "--out", out, "--jobs", str(loop.cfg["collect"]["jobs"]), "--no-progress"]
    _run_tool("collect", "generate", cmd, os.path.join(ctx.work_dir, "generate.log"), ctx)
    entries = M.entries(M.load(out))
    files, sim_s = [], 0.0
    for run in ctx.inputs["plan"]:
        e = entries.get(run["name"] + ".h5")
        if e is None:
            raise StageError("collect: generate wrote no %s.h5 into %s (log: %s)"
                             % (run["name"], out, os.path.join(ctx.work_dir, "generate.log")))
        files.append(file_ref(os.path.join(out, e["file"])))
        sim_s += float(e["run"]["duration_s"])
    return {"files": files, "sim_time_s": round(sim_s, 1), "plan": file_ref(plan_path)}


def ros_collect(loop, rnd, ctx):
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
            world = E.load_world("collect", {"world": spec} if isinstance(spec, str) else spec, StageError)
            W.save(world, wpath + ".tmp")
            os.replace(wpath + ".tmp", wpath)
        # a world YAML: collect_many's seed then varies only the random walk and the sensor noise
        runs.append({k: run[k] for k in ("name", "seed", "detector", "duration", "rtf", "camera_model")
                     if k in run})
        runs[-1]["world"] = wpath
    plan_path = os.path.join(work, "plan.yaml")
    with open(plan_path, "w") as f:
        yaml.safe_dump({"runs": runs}, f, sort_keys=False)
    script = os.path.join(rospkg.RosPack().get_path("badgr"), "scripts", "collect_many")   # the bringup's
    cmd = [sys.executable, script, plan_path, "--data-dir", work, "--jobs", str(loop.cfg["collect"]["jobs"])]
    _run_tool("collect", "collect_many", cmd, os.path.join(work, "collect_many.log"), ctx)
    bags, sim_s = [], 0.0
    for run in runs:
        rd = os.path.join(work, run["name"])
        done = read_json(os.path.join(rd, "COMPLETE")) or {}
        sim_s += float(done.get("sim_s", 0.0))
        bags += _bags_of(rd)
    return {"bags": bags, "sim_time_s": round(sim_s, 1), "plan": file_ref(plan_path)}


def _dataset_file(f, rnd):
    """The export stage's record of one dataset file of round rnd (its manifest entry ``f``)."""
    return {"file": f["file"], "round": rnd, "steps": f["steps"],
            "collisions": f["stats"].get("collisions", 0), "source_sha256": f["source_sha256"],
            "settings_sha256": f["settings_sha256"]}


def export_stage(loop, rnd, ctx):
    """The dataset files of every round so far: generate's passed through, or the bags exported."""
    if "generated" in ctx.inputs:
        return generated_files(loop, rnd, ctx)
    return export_bags(loop, rnd, ctx)


def generated_files(loop, rnd, ctx):
    """generate's files (labelled as they were written) passed through from the dataset's manifest, with
    each file's sha256 (a generated file's source_sha256 is its plan entry's digest, not its content)."""
    from badgr_learning.generate import manifest as M
    out = ctx.inputs["dataset_dir"]
    entries = M.entries(M.load(out))
    files = []
    for col in ctx.inputs["generated"]:
        for ref in col["files"]:
            e = entries.get(os.path.basename(ref["path"]))
            if e is None:
                raise StageError("export: %s is not in %s" % (ref["path"], os.path.join(out, M.NAME)))
            files.append(dict(_dataset_file(e, col["round"]), sha256=e["sha256"]))
    ctx.log("export: %d generated files (labelled by generate), %d steps" % (
        len(files), sum(f["steps"] for f in files)))
    return {"files": files, "failed": []}


def export_bags(loop, rnd, ctx):
    """Export every bag collected so far into DIR/dataset: export skips those already exported with the same
    settings (so only the new bags are exported) and relabels all when the settings changed."""
    from badgr_learning import export as X
    out = ctx.inputs["dataset_dir"]
    settings = loop.cfg["export"]["settings"]
    s, _ = X.load_settings(settings) if settings else (X.ExportSettings(), None)
    round_of = {}
    paths = []
    for entry in ctx.inputs["bags"]:
        for b in entry["bags"]:
            round_of[os.path.splitext(os.path.basename(b["path"]))[0]] = entry["round"]
            paths.append(b["path"])
    res = X.export(paths, out, s, jobs=loop.cfg["export"]["jobs"], progress=False)
    for r in res["failed"]:
        ctx.log("export: FAILED (left out): %s" % r["error"])
    ctx.log("export: %d exported, %d already exported, %d failed; %d steps in %s"
            % (len(res["exported"]), len(res["skipped"]), len(res["failed"]), res["manifest"]["total_steps"],
               out))
    files = []
    for f in res["manifest"]["files"]:
        stem = os.path.splitext(f["file"])[0]
        if stem in round_of:
            files.append(_dataset_file(f, round_of[stem]))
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
    log_path = os.path.join(work, "train.log")
    ctx.log("train: %s %d steps from %s (log: %s)" % (
        "resuming" if resume else "fine-tuning", inp["config"]["steps"], inp["init"]["path"], log_path))
    _run_tool("train", "train", cmd, log_path, ctx, echo=False)
    metrics = read_json(os.path.join(run_dir, "metrics.json")) or {}
    return {"model": file_ref(os.path.join(run_dir, "model.pt")),
            "model_state": file_ref(os.path.join(run_dir, "model_state.pt")),
            "metrics": {k: metrics.get(k) for k in ("loss", "collision", "bumpy", "position", "step",
                                                    "split", "holdout_files", "train_files")}}


def experiment_for(exp_path, model, methods):
    """The target experiment with only ``methods`` (badgr ones, named as entries.methods names them), each
    using ``model``; world YAMLs and other relative paths made absolute so the copy can live anywhere."""
    with open(exp_path) as f:
        raw = copy.deepcopy(yaml.safe_load(f))
    base = os.path.dirname(os.path.abspath(exp_path))
    raw["name"] = str(raw.get("name", os.path.splitext(os.path.basename(exp_path))[0]))
    for w in raw.get("worlds", []):
        if isinstance(w, dict) and isinstance(w.get("world"), str):
            w["world"] = os.path.join(base, os.path.expanduser(w["world"]))
    entries = E.methods("methods", raw["methods"], base)
    raw["methods"] = [dict(m, name=e["name"], model=os.path.abspath(model))
                      for m, e in zip(raw["methods"], entries) if e["name"] in methods]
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
