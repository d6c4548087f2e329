"""The improve loop's reports: a round's report (data added, holdout metrics, success before / after, the
decision) and the loop's summary (every round, the final model), each a JSON record and its markdown."""
import math

from badgr_eval.improve.decide import success_of


def round_report(r, kept, reason, current, candidate, methods, metric, collected, exported, trained,
                 holdout):
    """Round r's record: ``current`` / ``candidate`` {"model", "eval", "round"}, the outputs of its
    collect / export / train stages, its holdout file names."""
    new = [f for f in exported["files"] if f["round"] == r]
    before = success_of(current["eval"], methods, metric)
    after = success_of(candidate["eval"], methods, metric)
    # a ROS collection's bags, or the runs generate wrote (one file each)
    chunks = {"bags": len(collected["bags"])} if "bags" in collected else \
        {"generated_runs": len(collected["files"])}
    return {
        "round": r, "kept": kept, "reason": reason, "metric": metric, "methods": methods,
        "data_added": dict(chunks, sim_time_s=collected.get("sim_time_s"),
                           files=len(new), steps=sum(f["steps"] for f in new),
                           collisions=sum(f.get("collisions", 0) for f in new), holdout_files=holdout),
        "holdout": trained.get("metrics", {}),
        "success_before": {"model": current["model"]["path"], "from_round": current["round"],
                           "successes": before[0], "episodes": before[1], "errors": before[2]},
        "success_after": {"model": candidate["model"]["path"], "successes": after[0], "episodes": after[1],
                          "errors": after[2]},
        "model_after_round": (candidate if kept else current)["model"]["path"],
    }


def loop_summary(name, rounds, current, metric, methods, starting_eval, ran, skipped):
    """The loop's record: its round reports, the final (last kept) model, the starting model's success
    (``starting_eval``: round 0's evaluate outputs), the stages run and skipped by this invocation."""
    return {"name": name, "rounds": rounds, "final_model": current["model"]["path"],
            "final_model_round": current["round"], "metric": metric, "methods": methods,
            "starting_success": list(success_of(starting_eval, methods, metric)),
            "stages_run": list(ran), "stages_skipped": list(skipped)}


def _fmt(v, spec="%.3f"):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else spec % v


def report_md(r):
    """A round's report as markdown."""
    h = r["holdout"] or {}
    col, bumpy, pos = h.get("collision") or {}, h.get("bumpy") or {}, h.get("position") or {}
    d = r["data_added"]
    b, a = r["success_before"], r["success_after"]
    chunks = ("bags", d["bags"]) if "bags" in d else ("generated runs", d["generated_runs"])
    lines = [
        "# Round %d: %s" % (r["round"], "kept" if r["kept"] else "rejected"), "",
        r["reason"], "",
        "| data added | |", "|---|---|",
        "| %s | %d (%s s of sim time) |" % (chunks + (_fmt(d["sim_time_s"], "%.0f"),)),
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
    """The loop's summary as markdown: one row per round."""
    lines = ["# Self-improvement loop: %s" % s["name"], "",
             "Starting model: %s %d/%d." % (s["metric"], s["starting_success"][0], s["starting_success"][1]),
             "",
             "| round | new steps | collisions | holdout loss | collision AUC | %s before | after | "
             "decision |" % s["metric"], "|---|---|---|---|---|---|---|---|"]
    for r in s["rounds"]:
        h = r["holdout"] or {}
        lines.append("| %d | %d | %d | %s | %s | %d/%d | %d/%d | %s |" % (
            r["round"], r["data_added"]["steps"], r["data_added"]["collisions"], _fmt(h.get("loss")),
            _fmt((h.get("collision") or {}).get("auc")), r["success_before"]["successes"],
            r["success_before"]["episodes"], r["success_after"]["successes"], r["success_after"]["episodes"],
            "kept" if r["kept"] else "rejected"))
    lines += ["", "Final model (round %d): %s" % (s["final_model_round"], s["final_model"]), ""]
    return "\n".join(lines)
