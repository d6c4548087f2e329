"""Summary of episode records in the paper's shape: per method counts of each outcome, bumpiness and time
to goal over the successful runs, success with a Wilson 95 % interval, and what made them (the records'
provenance, badgr_eval.provenance); summary.json, summary.md and one figure per world (badgr_eval.figures)."""
import glob
import json
import math
import os
import sys

from badgr_eval import provenance as P
from badgr_eval.outcome import OUTCOMES

Z95 = 1.959963984540054


def wilson(k, n, z=Z95):
    """Wilson score interval (lo, hi) of k successes in n trials; (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def mean_std(values):
    """(mean, sample std with ddof 1; 0 for one value); (None, None) for none."""
    vals = [float(v) for v in values if v is not None]
    if not vals:
        return None, None
    m = sum(vals) / len(vals)
    if len(vals) == 1:
        return m, 0.0
    return m, math.sqrt(sum((v - m) ** 2 for v in vals) / (len(vals) - 1))


def load_records(dirs):
    """Records of every DIR/records/*.json (or DIR/*.json); a later duplicate episode id replaces an
    earlier one only if the earlier is an error. Returns (records sorted by id, {world: world YAML path})."""
    by_id, worlds, digests = {}, {}, {}
    for d in dirs:
        files = (sorted(glob.glob(os.path.join(d, "records", "*.json")))
                 or sorted(glob.glob(os.path.join(d, "*.json"))))
        for path in files:
            if os.path.basename(path).startswith("summary"):
                continue
            with open(path) as f:
                rec = json.load(f)
            if "episode" not in rec or "outcome" not in rec:
                continue
            dg = rec.get("world_digest")
            if dg and digests.setdefault(rec.get("world"), dg) != dg:
                raise ValueError("%s: world %s differs from the same-named world of other records (digest "
                                 "%s, not %s): do not merge these directories"
                                 % (path, rec["world"], dg, digests[rec["world"]]))
            old = by_id.get(rec["episode"])
            if old is None or old["outcome"] == "error":
                by_id[rec["episode"]] = rec
            wf = os.path.join(d, rec.get("world_file", ""))
            if rec.get("world") and os.path.isfile(wf):
                worlds.setdefault(rec["world"], wf)
    return [by_id[k] for k in sorted(by_id)], worlds


def aggregate(records):
    """Per-method summary of a list of records (all of one method, or any subset)."""
    out = {"n": len(records)}
    for o in OUTCOMES:
        out[o] = sum(1 for r in records if r["outcome"] == o)
    out["success"] = out.pop("goal")
    ok = [r for r in records if r["outcome"] == "goal"]
    out["success_gt"] = sum(1 for r in ok if r.get("success_gt"))
    lo, hi = wilson(out["success"], out["n"])
    out["success_wilson95"] = [round(lo, 4), round(hi, 4)]
    bm, bs = mean_std(r.get("bumpiness_mean_radps") for r in ok)
    out["bumpiness_mean"], out["bumpiness_std"] = round_or_none(bm, 4), round_or_none(bs, 4)
    tm, ts = mean_std(r.get("time_to_goal_s") for r in ok)
    out["time_to_goal_mean"], out["time_to_goal_std"] = round_or_none(tm, 2), round_or_none(ts, 2)
    # distance travelled (the ground-truth path) in every run, whatever its end: the paper's measure of a
    # model that fails (Sec. V-C: "travelled farther before colliding")
    dm, ds = mean_std(r.get("path_length_m") for r in records)
    out["distance_mean_m"], out["distance_std_m"] = round_or_none(dm, 2), round_or_none(ds, 2)
    gd, _ = mean_std(r.get("goal_true_distance_m") for r in ok)
    out["goal_true_distance_mean_m"] = round_or_none(gd, 2)
    fr = {}
    for r in ok:
        for k, v in (r.get("terrain_fraction") or {}).items():
            fr[k] = fr.get(k, 0.0) + v / len(ok)
    out["terrain_fraction_success"] = {k: round(v, 3) for k, v in sorted(fr.items())}
    rates = [r.get("planner_rate_hz") for r in records if r.get("planner_rate_hz")]
    out["planner_rate_min_hz"] = round_or_none(min(rates), 2) if rates else None
    targets = [r.get("planner_rate_target_hz") for r in records if r.get("planner_rate_target_hz")]
    out["planner_rate_target_hz"] = targets[0] if targets else None
    out["stale_input_stops"] = sum(r.get("stale_input_stops", 0) or 0 for r in records)
    lowered = [r.get("rtf_final") for r in records if r.get("rtf_changes")]
    out["rtf_lowered"] = len(lowered)            # episodes whose rtf cap the guard lowered (rtf_guard)
    out["rtf_min"] = round_or_none(min(lowered), 3) if lowered else None
    return out


def summarize(records):
    methods, by_world = {}, {}
    order = []
    for r in records:
        if r["method"] not in order:
            order.append(r["method"])
    for m in order:
        methods[m] = aggregate([r for r in records if r["method"] == m])
    for w in sorted({r["world"] for r in records}):
        by_world[w] = {m: aggregate([r for r in records if r["method"] == m and r["world"] == w])
                       for m in order if any(r["method"] == m and r["world"] == w for r in records)}
    errors = [{"episode": r["episode"], "reason": r.get("reason", "")}
              for r in records if r["outcome"] == "error"]
    return {"experiments": sorted({r.get("experiment", "") for r in records}), "episodes": len(records),
            "methods": methods, "by_world": by_world, "errors": errors, "provenance": P.merge(records)}


def reproduce(summ, ref):
    """Compare a rerun's summary with a reference summary (a committed summary.json): per method of the
    rerun, is its success fraction inside the reference's Wilson 95 % interval? Returns (rows, ok): rows
    {method: {"n", "success", "ref_n", "ref_success", "ref_wilson95", "within"}}, "within" None where the
    reference has no such method; ok is True when the two share a method and every shared one is within."""
    rows, ok = {}, True
    for m, s in summ["methods"].items():
        r = ref.get("methods", {}).get(m)
        row = {"n": s["n"], "success": s["success"]}
        if r is None:
            row.update(ref_n=None, ref_success=None, ref_wilson95=None, within=None)
        else:
            lo, hi = r.get("success_wilson95") or wilson(r["success"], r["n"])
            frac = s["success"] / s["n"] if s["n"] else 0.0
            # the interval is rounded to 4 places in summary.json: compare at that precision
            within = bool(s["n"]) and round(lo, 4) <= round(frac, 4) <= round(hi, 4)
            row.update(ref_n=r["n"], ref_success=r["success"], ref_wilson95=[lo, hi], within=within)
            ok = ok and within
        rows[m] = row
    return rows, ok and any(r["within"] is not None for r in rows.values())


def reproduce_markdown(rows, ok, ref_path):
    lines = ["# Reproduction against %s" % ref_path, "",
             "A method reproduces when its success fraction here lies inside the reference's Wilson 95 % "
             "interval.", "",
             "| method | success here | reference | reference Wilson 95 % | reproduced |",
             "|---|---|---|---|---|"]
    for m, r in rows.items():
        if r["within"] is None:
            lines.append("| %s | %d/%d | - | - | not in the reference |" % (m, r["success"], r["n"]))
        else:
            lines.append("| %s | %d/%d | %d/%d | %.2f-%.2f | %s |" % (
                m, r["success"], r["n"], r["ref_success"], r["ref_n"], r["ref_wilson95"][0],
                r["ref_wilson95"][1], "yes" if r["within"] else "**no**"))
    shared = [r for r in rows.values() if r["within"] is not None]
    lines += ["", "%s: %d of %d shared methods within the reference's interval." % (
        "reproduced" if ok and shared else "NOT reproduced", sum(1 for r in shared if r["within"]),
        len(shared))]
    return "\n".join(lines) + "\n"


def _fmt(v, nd=3, pm=None):
    if v is None:
        return "-"
    s = "%.*f" % (nd, v)
    if pm is not None:
        s += " +- %.*f" % (nd, pm)
    return s


def _table(rows):
    head = ("| method | n | success (Wilson 95 %) | success by ground truth | collision | trapped | timeout "
            "| error | bumpiness, successful [rad/s] | time to goal [s] | planner rate min/target [Hz] "
            "| distance travelled, all runs [m] |")
    lines = [head, "|" + "---|" * 12]
    for name, s in rows.items():
        lo, hi = s["success_wilson95"]
        rate = "-" if s["planner_rate_min_hz"] is None else "%.1f / %g" % (s["planner_rate_min_hz"],
                                                                           s["planner_rate_target_hz"] or 0)
        lines.append("| %s | %d | %d/%d (%.2f-%.2f) | %d/%d | %d | %d | %d | %d | %s | %s | %s | %s |" % (
            name, s["n"], s["success"], s["n"], lo, hi, s["success_gt"], s["n"], s["collision"], s["trapped"],
            s["timeout"], s["error"], _fmt(s["bumpiness_mean"], 3, s["bumpiness_std"]),
            _fmt(s["time_to_goal_mean"], 1, s["time_to_goal_std"]), rate,
            _fmt(s.get("distance_mean_m"), 1, s.get("distance_std_m"))))
    return lines


def markdown(summ, figures=()):
    lines = ["# Experiment summary: %s" % ", ".join(summ["experiments"]), "",
             "%d episodes. success = the planner reported the goal; success by ground truth = also within "
             "the goal radius + GPS allowance of the true goal (records: goal_radius_m, gps_allowance_m). "
             "Bumpiness: mean over successful runs of each run's mean events/bumpiness angular_speed_radps "
             "(+- sample std); time to goal likewise." % summ["episodes"], "", "## All worlds", ""]
    lines += _table(summ["methods"])
    if any(os.path.basename(f) == "fig_methods.png" for f in figures):
        lines += ["", "![methods](fig_methods.png)"]
    for w, rows in summ["by_world"].items():
        lines += ["", "## %s" % w, ""] + _table(rows)
        for f in figures:
            if os.path.basename(f) == "fig_%s.png" % w:
                lines += ["", "![%s](%s)" % (w, os.path.basename(f))]
    slow = [(m, s) for m, s in summ["methods"].items()
            if s["planner_rate_min_hz"] and s["planner_rate_target_hz"]
            and s["planner_rate_min_hz"] < 0.9 * s["planner_rate_target_hz"]]
    for m, s in slow:
        lines += ["", "**Warning**: %s's planner fell to %.1f Hz of sim time (target %g Hz): lower rtf."
                  % (m, s["planner_rate_min_hz"], s["planner_rate_target_hz"])]
    for m, s in summ["methods"].items():
        if s.get("rtf_lowered"):
            lines += ["", "Note: %s's planner fell behind its rate in %d of %d episodes; the runner lowered "
                      "the simulator's rtf cap there (to %g at least) so that it kept its rate."
                      % (m, s["rtf_lowered"], s["n"], s["rtf_min"])]
    if summ["errors"]:
        lines += ["", "## Errors", ""] + ["- %s: %s" % (e["episode"], e["reason"]) for e in summ["errors"]]
    if summ.get("provenance"):
        lines += ["", "## Provenance", ""] + provenance_lines(summ["provenance"])
    return "\n".join(lines) + "\n"


def _val(v):
    if isinstance(v, dict) and "mixed" in v:
        return "mixed: " + "; ".join(_val(x) for x in v["mixed"])
    if isinstance(v, dict) and "commit" in v:
        if v["commit"] is None:
            return v.get("reason", "unknown")
        return v["commit"][:12] + (" (tree dirty)" if v.get("dirty") else "")
    if isinstance(v, dict) and "cores" in v:
        return "%s, %s cores" % (v.get("model") or "model unknown", v.get("cores") or "?")
    return "-" if v is None else str(v)


def provenance_lines(prov):
    """The provenance block as markdown lines: the run's keys, then a table of each method's model files
    (sha256, first 12 hex digits) and planner overrides."""
    dates = prov.get("episodes_utc")
    lines = ["- code: %s" % _val(prov.get("git")),
             "- experiment YAML sha256: %s" % _val(prov.get("experiment_sha256")),
             "- lockstep: %s, latency_s: %s" % (_val(prov.get("lockstep")), _val(prov.get("latency_s"))),
             "- CPU: %s" % _val(prov.get("cpu")),
             "- episodes: %s" % (" to ".join(dates) if dates else "-")]
    if prov.get("records_without_provenance"):
        lines.append("- records without provenance: %d" % prov["records_without_provenance"])
    if prov.get("reason"):
        lines.append("- %s" % prov["reason"])
    if prov.get("reconstructed"):
        lines.append("- reconstructed: %s" % prov["reconstructed"])
    if prov.get("methods"):
        lines += ["", "| method | model.pt sha256 | model.json sha256 | planner overrides |",
                  "|---|---|---|---|"]
        for name, m in prov["methods"].items():
            if "mixed" in m:
                lines.append("| %s | mixed (%d blocks) | | |" % (name, len(m["mixed"])))
                continue
            none = "unknown" if m.get("policy") in P.LEARNED_POLICIES else "-"
            lines.append("| %s | %s | %s | %s |" % (
                name, (m.get("model_sha256") or none)[:12], (m.get("model_json_sha256") or none)[:12],
                ", ".join("%s: %s" % kv for kv in sorted((m.get("planner") or {}).items())) or "-"))
    return lines


def write(dirs, out_dir, figures=True):
    from badgr_learning.fileio import write_json_atomic
    records, worlds = load_records(dirs)
    os.makedirs(out_dir, exist_ok=True)
    summ = summarize(records)
    figs = []
    if figures and records:
        from badgr_eval import figures as F
        figs = F.draw_all(records, worlds, out_dir)
        if len(summ["methods"]) > 1:
            figs.append(F.draw_methods(summ["methods"], os.path.join(out_dir, "fig_methods.png")))
    write_json_atomic(os.path.join(out_dir, "summary.json"), summ)
    md = markdown(summ, figs)
    tmp = os.path.join(out_dir, "summary.md.tmp")
    with open(tmp, "w") as f:
        f.write(md)
    os.replace(tmp, os.path.join(out_dir, "summary.md"))
    print(md, file=sys.stdout)
    return summ


def round_or_none(v, nd):
    return None if v is None else round(v, nd)
