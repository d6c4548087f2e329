"""Run an experiment: one worker process per episode (badgr_eval.episode), J side by side, resumable.

Output directory layout:
    DIR/experiment.yaml          the experiment as given (copied)
    DIR/worlds/<world>.yaml      every world, saved once, passed to the sim by absolute path
    DIR/records/<episode>.json   one record per finished episode (written atomically); a rerun skips these
    DIR/work/<episode>/          launch log, ROS_HOME and planner override while running (kept for errors)
    DIR/summary.json, DIR/summary.md, DIR/fig_<world>.png   written by summary (run calls it at the end)
    DIR/run.lock                 held (flock) while a run works in DIR, so a second run there is refused;
                                 shards share it and each holds its own run.shard-K-of-N.lock
"""
import atexit
import contextlib
import fcntl
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import uuid

import yaml

from badgr_eval import experiment as X
from badgr_eval import procs
from badgr_eval import provenance as P
from badgr_learning.fileio import write_json_atomic


def prepare(exp, out_dir, exp_path=None):
    """Save worlds and the experiment into out_dir; returns {world name: absolute world YAML path}."""
    from badgr_sim import world as W
    os.makedirs(os.path.join(out_dir, "worlds"), exist_ok=True)
    os.makedirs(os.path.join(out_dir, "records"), exist_ok=True)
    if exp_path:
        dst = os.path.join(out_dir, "experiment.yaml")
        if not os.path.exists(dst) or open(dst).read() != open(exp_path).read():
            shutil.copyfile(exp_path, dst)
    files = {}
    for w in exp["worlds"]:
        path = os.path.abspath(os.path.join(out_dir, "worlds", "%s.yaml" % w["name"]))
        if os.path.exists(path):
            # a resumed run must drive the same world as the records already there
            if X.world_digest(W.load(path)) != X.world_digest(w["world"]):
                raise X.ExperimentError("%s differs from world %s of the experiment: use another --out"
                                        % (path, w["name"]))
        else:
            W.save(w["world"], path + ".tmp")
            os.replace(path + ".tmp", path)
        files[w["name"]] = path
    return files


def method_provenance(exp, exp_path, repo_dir=None):
    """{method name: the provenance block of its episodes} (badgr_eval.provenance; the date is set again as
    each episode's record is written)."""
    run = P.run_block(exp, exp_path, repo_dir)
    blocks = {}
    for m in exp["methods"]:
        shipped = m["model"] is None and m["policy"] in P.LEARNED_POLICIES
        path = X.default_model() if shipped else m["model"]
        blocks[m["name"]] = P.episode_block(run, P.method_block(m, path, "default" if shipped else None))
    return blocks


def method_camera(m):
    """The sim camera of a method (navigate.launch's camera_model): the experiment's ``camera:``, else the
    model's (its model.json ``camera``; pinhole without one) for policy badgr, else pinhole. ExperimentError
    when the experiment's camera is not the model's: a model trained on one camera drives badly on the
    other. A model without a readable model.json is left to the planner to refuse."""
    from badgr_learning.camera import PINHOLE
    from badgr_learning.fileio import read_json
    from badgr_learning.model import model_camera
    if m["policy"] not in P.LEARNED_POLICIES:
        return m.get("camera") or PINHOLE["model"]
    path = os.path.join(os.path.dirname(m["model"] or X.default_model()), "model.json")
    meta = read_json(path)
    if not isinstance(meta, dict):
        return m.get("camera") or PINHOLE["model"]
    try:
        trained = model_camera(meta)["model"]
    except ValueError as e:
        raise X.ExperimentError("method %s: %s: %s" % (m["name"], path, e))
    if m.get("camera") and m["camera"] != trained:
        raise X.ExperimentError("method %s: camera %s, but its model was trained on the %s camera (%s): "
                                "drop camera: or give a model trained on %s images"
                                % (m["name"], m["camera"], trained, path, m["camera"]))
    return trained


def method_cameras(exp):
    """{method name: its sim camera} (method_camera), every method checked before any episode runs."""
    return {m["name"]: method_camera(m) for m in exp["methods"]}


def build_spec(exp, ep, out_dir, world_files, run_token, sim, keep_logs=False, bags=False, provenance=None,
               cameras=None):
    """The worker's SPEC of one episode; with ``bags`` navigate.launch records DIR/bags/<episode>.bag;
    ``provenance`` ({method name: block}, method_provenance) goes into the record (None without it);
    ``cameras`` ({method name: camera}, method_cameras; None: method_camera of this episode's method) is the
    sim's camera_model."""
    from badgr_sim.geo import LocalTangentPlane
    method = next(m for m in exp["methods"] if m["name"] == ep["method"])
    camera = cameras[method["name"]] if cameras else method_camera(method)
    world = next(w for w in exp["worlds"] if w["name"] == ep["world"])
    work = os.path.abspath(os.path.join(out_dir, "work", ep["id"]))
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    launch_args = {k: v for k, v in method["planner"].items() if k in X.PLANNER_LAUNCH_ARGS}
    launch_args["camera_model"] = camera
    override = {k: v for k, v in method["planner"].items() if k not in X.PLANNER_LAUNCH_ARGS}
    if bags:
        bag_dir = os.path.abspath(os.path.join(out_dir, "bags"))
        os.makedirs(bag_dir, exist_ok=True)
        launch_args["record"] = os.path.join(bag_dir, ep["id"] + ".bag")
    override_file = None
    if override:
        override_file = os.path.join(work, "planner_override.yaml")
        with open(override_file, "w") as f:
            yaml.safe_dump(override, f)
    origin = LocalTangentPlane(sim["gps_origin_lat_deg"], sim["gps_origin_lon_deg"])
    lat, lon, _ = origin.to_geodetic(ep["goal"]["x"], ep["goal"]["y"])
    target_rate = float(method["planner"].get("rate", exp["planner_rate_hz"]))
    record = {
        "schema": 1, "episode": ep["id"], "experiment": exp["name"], "world": ep["world"],
        "world_file": os.path.join("worlds", "%s.yaml" % ep["world"]), "world_source": world["source"],
        "world_digest": X.world_digest(world["world"]), "pair": ep["pair"], "run": ep["run"],
        "start": ep["start"], "goal": ep["goal"], "goal_latlon": [lat, lon], "method": method["name"],
        "policy": method["policy"], "model": method["model"] or "default", "planner": method["planner"],
        "noise_seed": ep["noise_seed"], "planner_seed": ep["planner_seed"], "rtf": method["rtf"],
        "sim_time_cap_s": exp["sim_time_cap_s"], "goal_radius_m": exp["goal_radius_m"],
        "gps_allowance_m": exp["gps_allowance_m"], "planner_rate_target_hz": target_rate,
        "lockstep": exp["lockstep"], "latency_s": exp["latency_s"], "camera": camera,
        "provenance": dict(provenance[method["name"]]) if provenance else None,
    }
    return {
        "id": ep["id"], "token": "%s:%s" % (run_token, ep["id"]), "work_dir": work,
        "record_path": os.path.abspath(os.path.join(out_dir, "records", ep["id"] + ".json")),
        "world_file": world_files[ep["world"]], "start": ep["start"], "goal": ep["goal"],
        "goal_latlon": [lat, lon], "method": method, "noise_seed": ep["noise_seed"],
        "planner_seed": ep["planner_seed"], "rtf": method["rtf"], "sim_time_cap_s": exp["sim_time_cap_s"],
        "goal_radius_m": exp["goal_radius_m"], "gps_allowance_m": exp["gps_allowance_m"],
        "trapped_window_s": exp["trapped_window_s"], "trapped_distance_m": exp["trapped_distance_m"],
        "stale_error_s": exp["stale_error_s"], "detectors": exp["detectors"], "detector": exp["detector"],
        "launch_args": launch_args, "override_file": override_file, "keep_logs": keep_logs,
        "lockstep": exp["lockstep"], "latency_s": exp["latency_s"], "record": record,
    }


class Runner:
    """Runs episodes in worker processes; ends them all on exit or on a signal."""

    def __init__(self, jobs=1):
        self.jobs = max(1, int(jobs))
        self.token = "badgr_eval-%d-%s" % (os.getpid(), uuid.uuid4().hex[:8])
        self.workers = {}
        self.lock = threading.Lock()
        self.interrupted = False
        atexit.register(self.cleanup)

    def install_signals(self):
        def on_signal(signum, frame):
            self.interrupted = True
            self.cleanup()
            raise SystemExit(128 + signum)
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, on_signal)

    def cleanup(self):
        with self.lock:
            workers = list(self.workers.values())
        for p in workers:
            if p.poll() is None:
                procs.kill_group(p.pid, signal.SIGTERM)   # the worker ends its launch in its finally
        deadline = time.monotonic() + 40.0
        for p in workers:
            while p.poll() is None and time.monotonic() < deadline:
                time.sleep(0.1)
            if p.poll() is None:
                procs.kill_group(p.pid, signal.SIGKILL)
                p.wait()
        procs.sweep(self.token, prefix=True)

    def run_one(self, spec):
        if self.interrupted:       # queued when the signal came: never started
            return None
        path = os.path.join(spec["work_dir"], "spec.json")
        with open(path, "w") as f:
            json.dump(spec, f, indent=1)
        err_path = os.path.join(spec["work_dir"], "worker.log")
        env = dict(os.environ, **{procs.TOKEN_VAR: spec["token"]})
        with open(err_path, "w") as err:
            p = subprocess.Popen([sys.executable, "-m", "badgr_eval.episode", path], env=env,
                                 stdout=err, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 start_new_session=True)
            with self.lock:
                self.workers[spec["id"]] = p
            rc = p.wait()
            with self.lock:
                self.workers.pop(spec["id"], None)
        if self.interrupted:
            return None
        if rc != 0 or not os.path.exists(spec["record_path"]):
            # a crash of the worker itself: recorded as an error so the experiment goes on
            procs.sweep(spec["token"])
            try:
                tail = open(err_path).read().strip().splitlines()[-1][:300]
            except (OSError, IndexError):
                tail = ""
            rec = dict(spec["record"], outcome="error", reason="runner worker exited with code %d: %s"
                       % (rc, tail), logs=spec["work_dir"])
            write_json_atomic(spec["record_path"], rec)
        with open(spec["record_path"]) as f:
            return json.load(f)

    def run(self, specs, progress=True):
        from concurrent.futures import ThreadPoolExecutor, as_completed
        from tqdm import tqdm
        records = []
        bar = tqdm(total=len(specs), unit="episode", disable=not progress, dynamic_ncols=True,
                   file=sys.stderr)
        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            futures = {pool.submit(self.run_one, s): s for s in specs}
            try:
                done = as_completed(futures)
                for fut in done:
                    rec = fut.result()
                    if rec is not None:
                        records.append(rec)
                        bar.set_postfix_str("%s: %s" % (rec["episode"], rec["outcome"]), refresh=False)
                    bar.update(1)
            except BaseException:
                # a signal (SystemExit from the handler): the pool's exit would otherwise start every queued
                # episode before returning
                self.interrupted = True
                for f in futures:
                    f.cancel()
                raise
        bar.close()
        return records


def _lock_holder(out_dir):
    """Who holds DIR's run lock, for the refusal: the pid of each shard whose lock is taken, else the pid
    written in run.lock by an unsharded run."""
    held = []
    for path in sorted(glob.glob(os.path.join(out_dir, "run.shard-*-of-*.lock"))):
        with open(path, "a+") as f:
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                f.seek(0)
                held.append("pid %s, %s" % (f.read().strip() or "unknown", os.path.basename(path)))
    if held:
        return "; ".join(held)
    try:
        with open(os.path.join(out_dir, "run.lock")) as f:
            return "pid %s, run.lock" % (f.read().strip() or "unknown")
    except OSError:
        return "pid unknown, run.lock"


def _take(path, shared):
    f = open(path, "a+")
    try:
        fcntl.flock(f, (fcntl.LOCK_SH if shared else fcntl.LOCK_EX) | fcntl.LOCK_NB)
    except OSError:
        f.close()
        return None
    if not shared:
        f.seek(0)
        f.truncate()
        f.write("%d\n" % os.getpid())
        f.flush()
    return f


def hold_run_lock(out_dir, shard=None):
    """Take DIR's run lock and return it (an ExitStack of the lock files), held until it is closed or the
    process ends. Two runs in
    one directory would run the same episodes in the same work folders, each deleting the other's; the
    second is refused with the holder's pid. An unsharded run holds DIR/run.lock alone; a shard K of N
    shares run.lock with the other shards (so an unsharded run is refused while any shard runs, and the
    reverse) and holds run.shard-K-of-N.lock alone."""
    paths = [(os.path.join(out_dir, "run.lock"), bool(shard))]
    if shard:
        paths.append((os.path.join(out_dir, "run.shard-%d-of-%d.lock" % tuple(shard)), False))
    with contextlib.ExitStack() as files:
        for path, shared in paths:
            f = _take(path, shared)
            if f is None:    # the files taken so far are closed as the ExitStack unwinds
                raise X.ExperimentError("%s is in use by another badgr_eval run (%s): wait for it to end or "
                                        "give another --out" % (out_dir, _lock_holder(out_dir)))
            files.enter_context(f)
        return files.pop_all()


def run_experiment(exp_path, out_dir, jobs=1, shard=None, progress=True, keep_logs=False, summarize=True,
                   methods=None, bags=False):
    """Run (or resume) the experiment's episodes of this shard (and of ``methods``, a list of method names,
    or all); returns (records run now, skipped count)."""
    sim = X.sim_settings()
    exp = X.load(exp_path, sim=sim)
    cameras = method_cameras(exp)    # a camera that is not its model's: refused before anything runs
    out_dir = os.path.abspath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    with hold_run_lock(out_dir, shard):   # held until the run ends
        world_files = prepare(exp, out_dir, exp_path)
        eps = X.select_methods(X.episodes(exp), exp, methods)
        if shard:
            eps = X.shard(eps, *shard)
        todo = [e for e in eps if not os.path.exists(os.path.join(out_dir, "records", e["id"] + ".json"))]
        skipped = len(eps) - len(todo)
        print("badgr_eval run: %s: %d episodes%s, %d done before, %d to run, %d jobs, rtf %g -> %s"
              % (exp["name"], len(eps), " (shard %d/%d)" % shard if shard else "", skipped, len(todo), jobs,
                 exp["rtf"], out_dir), file=sys.stderr)
        runner = Runner(jobs)
        runner.install_signals()
        prov = method_provenance(exp, exp_path)
        specs = [build_spec(exp, e, out_dir, world_files, runner.token, sim, keep_logs, bags, prov, cameras)
                 for e in todo]
        records = runner.run(specs, progress=progress)
        runner.cleanup()
        if summarize:
            from badgr_eval import summary
            summary.write([out_dir], out_dir)
        return records, skipped
