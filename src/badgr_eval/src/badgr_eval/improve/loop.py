"""The improve loop's rounds: round 0 evaluates the starting model, then each round collects (its plan:
collect_plan; through generate, or collect_many with via ros), exports (passes generate's files through),
fine-tunes, evaluates and decides, every step a stage of the stage engine
(badgr_learning.stage_engine), before the loop's summary is written."""
import copy
import os
import shutil

from badgr_eval.improve import report
from badgr_eval.improve.decide import decide
from badgr_eval.improve.errors import Refused, StageError
from badgr_eval.improve.holdout import pick_holdout
from badgr_learning.fileio import write_json_atomic
from badgr_learning.stage_engine import StageRunner, file_ref


#: what the train stage's inputs hold of each loop dataset file (sha256: a generated file's content; an
#: exported file's source_sha256 is its bag's content already)
LOOP_FILE_KEYS = ("file", "source_sha256", "settings_sha256", "sha256")


def collect_plan(cfg, rnd):
    """The round's collection runs: every target world split into chunks of at most chunk_s.
    Seeds (random walk, sensor noise): collect.seed + 1000 * round + chunk index over all worlds; the world is
    the entry's (its type + seed, or its world YAML) in every chunk. With collect.via ros these are
    collect_many's runs (with its rtf; camera_model when not the default pinhole); with generate, the plan
    entries of improve.stages.generate_plan (no rtf: generate runs at machine speed)."""
    c = cfg["collect"]
    ros = c["via"] == "ros"
    dur = c["sim_time_s"] / c["chunks"]
    runs = []
    k = 0
    for w in c["worlds"]:
        for j in range(c["chunks"]):
            run = {"name": "r%02d_%s_c%02d" % (rnd, w["name"], j), "world_name": w["name"],
                   "seed": int(c["seed"] + 1000 * rnd + k), "detector": w["detector"],
                   "duration": round(dur, 3)}
            if ros:
                run["rtf"] = c["rtf"]
                if c["camera"] != "pinhole":
                    run["camera_model"] = c["camera"]
            run["world_spec"] = w.get("world") or {"type": w["type"], "seed": w["seed"]}
            runs.append(run)
            k += 1
    return runs


def dataset_bytes_bound(cfg):
    """generate's files of one round, at most: every label step's image uncompressed (the export settings'
    rate and image size; badgr_learning.generate.runner.images_bytes), plus generate's per-world margin."""
    from badgr_learning.generate.runner import DISK_MARGIN_BYTES, images_bytes
    from badgr_learning.settings import load_settings
    c = cfg["collect"]
    try:
        settings, _ = load_settings(cfg["export"]["settings"])
    except ValueError as e:
        raise StageError("collect: export.settings: %s" % e)
    chunk_s = c["sim_time_s"] / c["chunks"]
    return c["chunks"] * len(c["worlds"]) * images_bytes(chunk_s, settings) + DISK_MARGIN_BYTES


class Loop:
    """The loop of a validated config (improve.config) writing into out_dir; ``stages`` replaces some of
    the real stages (improve.stages) by name."""

    def __init__(self, cfg, out_dir, stages=None, log=None, loop_path=None, disk_usage=shutil.disk_usage):
        from badgr_eval.improve.stages import REAL_STAGES
        self.cfg = cfg
        self.out_dir = os.path.abspath(out_dir)
        self.stages = dict(REAL_STAGES, **(stages or {}))
        self.runner = StageRunner(self.out_dir, log, prog="improve")
        self.log = self.runner.log
        self.loop_path = loop_path
        self.disk_usage = disk_usage

    def path(self, *p):
        return os.path.join(self.out_dir, *p)

    def experiment_input(self):
        v = self.cfg["evaluate"]
        return {"experiment": file_ref(v["experiment"]), "methods": v["methods"]}

    def check_disk(self, rnd):
        """Refused unless collect.min_free_gb plus the round's estimated data are free in out_dir: bags
        (collect.mb_per_sim_min x sim time) with via ros, generate's HDF5 files (their uncompressed bound,
        dataset_bytes_bound) with via generate."""
        c = self.cfg["collect"]
        if c["via"] == "ros":
            need_gb = c["mb_per_sim_min"] * c["sim_time_s"] / 60.0 * len(c["worlds"]) / 1024.0
            what = "this round's bags (collect.mb_per_sim_min x sim time)"
        else:
            need_gb = dataset_bytes_bound(self.cfg) / 1024.0 ** 3
            what = "this round's dataset files (generate's bound: uncompressed images)"
        os.makedirs(self.out_dir, exist_ok=True)
        free_gb = self.disk_usage(self.out_dir).free / 1024.0 ** 3
        if free_gb < c["min_free_gb"] + need_gb:
            raise Refused("round %d: %.1f GB free in %s, below collect.min_free_gb %.1f GB + %.1f GB for "
                          "%s: free some space or lower collect.min_free_gb"
                          % (rnd, free_gb, self.out_dir, c["min_free_gb"], need_gb, what))
        self.log("round %d: disk: %.1f GB free, this round needs about %.1f GB (+ %.1f GB kept free)"
                 % (rnd, free_gb, need_gb, c["min_free_gb"]))

    def copy_loop_file(self):
        dst = self.path("loop.yaml")
        with open(self.loop_path) as f:
            text = f.read()
        if not os.path.exists(dst) or open(dst).read() != text:
            with open(dst, "w") as f:
                f.write(text)

    def run(self):
        """Every round (finished stages skipped, an interrupted one resumed); returns the summary record."""
        cfg = self.cfg
        os.makedirs(self.out_dir, exist_ok=True)
        if self.loop_path:
            self.copy_loop_file()
        R = cfg["rounds"]
        model0 = file_ref(cfg["model"])
        ev0 = self.runner.run("round_00/evaluate", {"model": model0, **self.experiment_input()},
                              lambda ctx: self.stages["evaluate"](self, 0, ctx),
                              label="round 0/%d: evaluate the starting model" % R)
        current = {"model": model0, "eval": ev0, "round": 0, "label": "the starting model"}
        rounds, collected = [], []
        for r in range(1, R + 1):
            dec = self.run_round(r, current, collected)
            rounds.append(dec["report"])
            if dec["kept"]:
                current = dec["candidate"]
        return self.write_summary(rounds, current, ev0)

    def run_round(self, r, current, collected):
        """Round r's stages; ``collected``: every earlier round's bags or generated files (this round's are
        appended).
        Returns the decide stage's outputs plus the candidate."""
        cfg = self.cfg
        rk, tag = "round_%02d" % r, "round %d/%d: " % (r, cfg["rounds"])
        settings = cfg["export"]["settings"]
        settings_ref = file_ref(settings) if settings else None
        col_in = {"plan": collect_plan(cfg, r)}
        generate = cfg["collect"]["via"] == "generate"
        if generate:    # generate labels as it goes: the export settings and the camera are its inputs
            col_in.update(via="generate", camera=cfg["collect"]["camera"], settings=settings_ref,
                          dataset_dir=self.path("dataset"))
        col = self.runner.run(rk + "/collect", col_in, lambda ctx: self.stages["collect"](self, r, ctx),
                              before=lambda: self.check_disk(r), wipe_on_change=False, label=tag + "collect")
        collected.append(dict({"files": col["files"]} if generate else {"bags": col["bags"]}, round=r))
        exp = self.runner.run(rk + "/export", {
            "generated" if generate else "bags": collected, "settings": settings_ref,
            "dataset_dir": self.path("dataset")},
            lambda ctx: self.stages["export"](self, r, ctx), wipe_on_change=False, label=tag + "export")
        new = [f["file"] for f in exp["files"] if f["round"] == r and f["steps"] > 0]
        if not new:
            raise StageError("%sexport: the round's bags hold no usable step (see %s)"
                             % (tag, self.path(rk, "collect")))
        holdout = pick_holdout(new, cfg["train"]["holdout_fraction"])
        if len(new) == 1:
            self.log("%sonly one new dataset file with steps: it is the holdout; nothing new is trained on "
                     "(collect more chunks: collect.sim_time_s / collect.chunk_s)" % tag)
        tcfg = dict(copy.deepcopy(cfg["train_config"]),
                    holdout_bags=[os.path.splitext(h)[0] for h in holdout])
        data0 = {"dir": cfg["data"], "manifest": file_ref(os.path.join(cfg["data"], "manifest.json"))}
        tr = self.runner.run(rk + "/train", {
            "init": current["model"], "data": data0,
            "loop_files": [{k: f[k] for k in LOOP_FILE_KEYS if k in f}
                           for f in exp["files"] if f["steps"] > 0],
            "dataset_dir": self.path("dataset"), "config": tcfg},
            lambda ctx: self.stages["train"](self, r, ctx), label=tag + "train")
        ev = self.runner.run(rk + "/evaluate", {"model": tr["model"], **self.experiment_input()},
                             lambda ctx: self.stages["evaluate"](self, r, ctx), label=tag + "evaluate")
        candidate = {"model": tr["model"], "eval": ev, "round": r, "label": "round %d's model" % r}
        v = cfg["evaluate"]
        dec = self.runner.run(rk + "/decide", {"current": current, "candidate": candidate,
                                               "methods": v["methods"], "metric": v["metric"]},
                              lambda ctx: self.decide_stage(r, ctx, col, exp, tr, holdout),
                              label=tag + "decide")
        self.log("%s%s" % (tag, dec["reason"]))
        return dict(dec, candidate=candidate)

    def decide_stage(self, r, ctx, col, exp, tr, holdout):
        """Keep or reject round r's model; writes round_NN/report.json and report.md."""
        cur, cand = ctx.inputs["current"], ctx.inputs["candidate"]
        methods, metric = ctx.inputs["methods"], ctx.inputs["metric"]
        kept, reason = decide(cur, cand, methods, metric)
        rep = report.round_report(r, kept, reason, cur, cand, methods, metric, col, exp, tr, holdout)
        path = self.path("round_%02d" % r, "report.json")
        write_json_atomic(path, rep, sort_keys=True)
        with open(self.path("round_%02d" % r, "report.md"), "w") as f:
            f.write(report.report_md(rep))
        return {"kept": kept, "reason": reason, "report": rep, "report_file": file_ref(path)}

    def write_summary(self, rounds, current, ev0):
        v = self.cfg["evaluate"]
        s = report.loop_summary(self.cfg["name"], rounds, current, v["metric"], v["methods"], ev0,
                                self.runner.ran, self.runner.skipped)
        write_json_atomic(self.path("summary.json"), s, sort_keys=True)
        with open(self.path("summary.md"), "w") as f:
            f.write(report.summary_md(s))
        self.log("summary: %s (final model: %s)" % (self.path("summary.md"), s["final_model"]))
        return s
