"""Paired comparison of two methods (or two models) on the same episodes: records matched by world, pair,
run and noise seed; the difference in success with Newcombe's 95 % interval for paired proportions and
McNemar's exact p-value, and the difference in time to goal over the episodes both reached with a seeded
paired-bootstrap 95 % interval; compare.json and compare.md.

ROS-free (numpy, scipy). Differences are A - B: name the candidate A and the reference B.
"""
import math
import os

import numpy as np

from badgr_eval import summary as S

#: the fields that make two records the same episode (the method aside)
EPISODE_KEY = ("world", "pair", "run", "noise_seed")
BOOTSTRAP_RESAMPLES = 10000


class CompareError(ValueError):
    """Two record sets that cannot be compared (one line: what differs)."""


def methods_of(records):
    """Method names in first-seen order."""
    out = []
    for r in records:
        if r["method"] not in out:
            out.append(r["method"])
    return out


def pick_method(records, name, other, side):
    """The method of one side: ``name`` if given, else the side's only method, else ``other`` (the other
    side's name) where this side holds it; refuses otherwise, naming the methods there."""
    have = methods_of(records)
    if not have:
        raise CompareError("%s holds no episode records" % side)
    if name is None:
        if len(have) == 1:
            return have[0]
        if other is not None and other in have:
            return other
        raise CompareError("%s holds methods %s: name one with --method-%s" % (side, ", ".join(have),
                                                                               side[-1].lower()))
    if name not in have:
        raise CompareError("%s has no method %r (it holds %s)" % (side, name, ", ".join(have) or "none"))
    return name


def episode_key(r):
    return tuple(r.get(k) for k in EPISODE_KEY)


def _key_text(k):
    return "%s pair %s run %s seed %s" % k


def match(recs_a, recs_b):
    """[(a, b)] of the records of the two sides with the same episode key, in key order; refuses when the two
    sets of episodes differ or a matched pair's world or start and goal differ."""
    a = {episode_key(r): r for r in recs_a}
    b = {episode_key(r): r for r in recs_b}
    if len(a) != len(recs_a) or len(b) != len(recs_b):
        raise CompareError("a side holds two records of one episode (world, pair, run, noise seed)")
    only_a, only_b = sorted(set(a) - set(b), key=str), sorted(set(b) - set(a), key=str)
    if only_a or only_b:
        raise CompareError("the episode sets differ: %d only in A (%s), %d only in B (%s); compare runs of "
                           "the same experiment" % (len(only_a), "; ".join(_key_text(k) for k in only_a[:3])
                                                    or "-", len(only_b),
                                                    "; ".join(_key_text(k) for k in only_b[:3]) or "-"))
    pairs = []
    for k in sorted(a, key=str):
        ra, rb = a[k], b[k]
        da, db = ra.get("world_digest"), rb.get("world_digest")
        if da and db and da != db:
            raise CompareError("%s: the world differs (digest %s in A, %s in B)" % (_key_text(k), da, db))
        if ra.get("start") != rb.get("start") or ra.get("goal") != rb.get("goal"):
            raise CompareError("%s: start or goal differs between A and B" % _key_text(k))
        pairs.append((ra, rb))
    return pairs


def newcombe_paired(a11, a10, a01, a00, z=S.Z95):
    """Newcombe's (1998, method 10) interval for p_A - p_B of paired binary outcomes: a10 episodes only A
    succeeded, a01 only B, a11 both, a00 neither; hybrid of the two Wilson intervals with the phi
    correlation (0 when a margin is empty). Returns (lo, hi)."""
    n = a11 + a10 + a01 + a00
    if n == 0:
        return -1.0, 1.0
    p1, p2 = (a11 + a10) / n, (a11 + a01) / n
    l1, u1 = S.wilson(a11 + a10, n, z)
    l2, u2 = S.wilson(a11 + a01, n, z)
    margins = (a11 + a10) * (a01 + a00) * (a11 + a01) * (a10 + a00)
    phi = (a11 * a00 - a10 * a01) / math.sqrt(margins) if margins else 0.0
    d = p1 - p2
    lo = d - math.sqrt(max(0.0, (p1 - l1) ** 2 - 2 * phi * (p1 - l1) * (u2 - p2) + (u2 - p2) ** 2))
    hi = d + math.sqrt(max(0.0, (u1 - p1) ** 2 - 2 * phi * (u1 - p1) * (p2 - l2) + (p2 - l2) ** 2))
    return max(-1.0, lo), min(1.0, hi)


def mcnemar_exact(a10, a01):
    """Two-sided exact McNemar p-value: the binomial test of the discordant pairs at 1/2 (1 when none)."""
    if a10 + a01 == 0:
        return 1.0
    from scipy.stats import binomtest
    return float(binomtest(min(a10, a01), a10 + a01, 0.5).pvalue)


def paired_bootstrap_mean(diffs, seed=0, resamples=BOOTSTRAP_RESAMPLES):
    """(mean, lo, hi): the mean of paired differences and the 2.5 / 97.5 percentiles of the mean over
    ``resamples`` resamplings of the pairs with replacement (numpy's default_rng(seed)); None for none."""
    d = np.asarray(diffs, dtype=float)
    if d.size == 0:
        return None
    rng = np.random.default_rng(seed)
    means = d[rng.integers(0, d.size, size=(resamples, d.size))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(d.mean()), float(lo), float(hi)


def compare(recs_a, recs_b, method_a=None, method_b=None, seed=0):
    """The comparison of method A's records with method B's (each list: one run directory's records).
    Episodes that ended in error on either side are left out of both and listed."""
    ma = pick_method(recs_a, method_a, method_b, "DIR_A")
    mb = pick_method(recs_b, method_b, ma, "DIR_B")
    pairs = match([r for r in recs_a if r["method"] == ma], [r for r in recs_b if r["method"] == mb])
    errors = [_key_text(episode_key(a)) for a, b in pairs if "error" in (a["outcome"], b["outcome"])]
    pairs = [(a, b) for a, b in pairs if "error" not in (a["outcome"], b["outcome"])]
    ok = [(a["outcome"] == "goal", b["outcome"] == "goal") for a, b in pairs]
    a11 = sum(1 for x, y in ok if x and y)
    a10 = sum(1 for x, y in ok if x and not y)
    a01 = sum(1 for x, y in ok if y and not x)
    a00 = len(ok) - a11 - a10 - a01
    n = len(ok)
    lo, hi = newcombe_paired(a11, a10, a01, a00)
    both = [(a, b) for a, b in pairs if a["outcome"] == "goal" and b["outcome"] == "goal"
            and a.get("time_to_goal_s") is not None and b.get("time_to_goal_s") is not None]
    boot = paired_bootstrap_mean([a["time_to_goal_s"] - b["time_to_goal_s"] for a, b in both], seed)
    r = S.round_or_none
    ttg_a, ttg_b = [a["time_to_goal_s"] for a, _ in both], [b["time_to_goal_s"] for _, b in both]
    return {
        "method_a": ma, "method_b": mb, "episodes": n, "excluded_error": errors,
        "success": {"a": a11 + a10, "b": a11 + a01, "both": a11, "only_a": a10, "only_b": a01,
                    "neither": a00, "difference": r((a10 - a01) / n if n else None, 4),
                    "difference_ci95": [r(lo, 4), r(hi, 4)], "ci_method": "Newcombe 1998 method 10",
                    "mcnemar_exact_p": r(mcnemar_exact(a10, a01), 4)},
        "time_to_goal": {"episodes_both_reached": len(both), "a_mean_s": r(_mean(ttg_a), 2),
                         "b_mean_s": r(_mean(ttg_b), 2), "difference_mean_s": r(boot[0], 2) if boot else None,
                         "difference_ci95_s": [r(boot[1], 2), r(boot[2], 2)] if boot else None,
                         "ci_method": "paired bootstrap, %d resamples, seed %d"
                                      % (BOOTSTRAP_RESAMPLES, seed)},
    }


def markdown(c, dir_a, dir_b):
    s, t = c["success"], c["time_to_goal"]
    n = c["episodes"]
    lines = ["# Comparison: %s (A, %s) vs %s (B, %s)" % (c["method_a"], dir_a, c["method_b"], dir_b), "",
             "%d episodes matched by world, pair, run and noise seed; differences are A - B." % n, "",
             "| measure | A | B | A - B (95 % interval) | p |", "|---|---|---|---|---|",
             "| reached goal | %d/%d | %d/%d | %s (%s to %s) | %s (McNemar exact; %d only A, %d only B) |" % (
                 s["a"], n, s["b"], n, _fmt(s["difference"], 3), _fmt(s["difference_ci95"][0], 3),
                 _fmt(s["difference_ci95"][1], 3), _fmt(s["mcnemar_exact_p"], 4), s["only_a"], s["only_b"])]
    ci = t["difference_ci95_s"] or [None, None]
    lines.append("| time to goal, both reached (%d) [s] | %s | %s | %s (%s to %s) | - |" % (
        t["episodes_both_reached"], _fmt(t["a_mean_s"], 1), _fmt(t["b_mean_s"], 1),
        _fmt(t["difference_mean_s"], 1), _fmt(ci[0], 1), _fmt(ci[1], 1)))
    lines += ["", "Success interval: %s; time interval: %s." % (s["ci_method"], t["ci_method"])]
    if c["excluded_error"]:
        lines += ["", "Left out (an error on either side): " + "; ".join(c["excluded_error"])]
    return "\n".join(lines) + "\n"


def write(dir_a, dir_b, out_dir, method_a=None, method_b=None, seed=0):
    """Compare the records of two run directories; writes out_dir/compare.json and compare.md and returns
    (comparison, markdown). The comparison also holds each side's provenance (badgr_eval.provenance)."""
    from badgr_eval import provenance as P
    recs_a, _ = S.load_records([dir_a])
    recs_b, _ = S.load_records([dir_b])
    for d, recs in ((dir_a, recs_a), (dir_b, recs_b)):
        if not recs:
            raise CompareError("%s holds no episode records (DIR/records/*.json)" % d)
    c = compare(recs_a, recs_b, method_a, method_b, seed)
    c["dir_a"], c["dir_b"] = os.path.abspath(dir_a), os.path.abspath(dir_b)
    c["provenance_a"] = P.merge([r for r in recs_a if r["method"] == c["method_a"]])
    c["provenance_b"] = P.merge([r for r in recs_b if r["method"] == c["method_b"]])
    md = markdown(c, dir_a, dir_b)
    _write_outputs(out_dir, "compare", c, md)
    return c, md


def _write_outputs(out_dir, stem, doc, md):
    """out_dir/STEM.json and STEM.md, each written whole (a temporary file renamed)."""
    from badgr_learning.fileio import write_json_atomic
    os.makedirs(out_dir, exist_ok=True)
    write_json_atomic(os.path.join(out_dir, stem + ".json"), doc)
    tmp = os.path.join(out_dir, stem + ".md.tmp")
    with open(tmp, "w") as f:
        f.write(md)
    os.replace(tmp, os.path.join(out_dir, stem + ".md"))


def _mean(v):
    return S.mean_std(v)[0]


def _fmt(v, nd):
    return "-" if v is None else "%.*f" % (nd, v)


# ------------------------------------------------------------------------------------------------ ranking
#: the declared order of candidates, and when the top one replaces the reference
RANK_RULE = ("success (more first), then collisions (fewer first), then the paired time-to-goal difference "
             "against the reference (shorter first); the top candidate is chosen when it reaches the goal "
             "more often than the reference on the same episodes, or as often and faster (the paired time "
             "difference's 95 % interval below 0), else the reference is kept")


def world_type(world):
    """'urban' of 'urban_103', 'offroad_dense' of 'offroad_dense_104' (a generated world's name), else
    the name itself (a world file's)."""
    head, _, tail = world.rpartition("_")
    return head if head and tail.isdigit() else world


def rank(records, reference, seed=0):
    """Every other method of one run directory's records against ``reference`` on identical episodes (the
    paired comparison of ``compare``), per world type too, ranked by RANK_RULE; {'reference', 'rule',
    'rows': [...], 'chosen'}."""
    have = methods_of(records)
    if reference not in have:
        raise CompareError("no method %r among %s" % (reference, ", ".join(have) or "none"))
    cands = [m for m in have if m != reference]
    if not cands:
        raise CompareError("only the reference %r: nothing to rank" % reference)
    types = sorted({world_type(r["world"]) for r in records})
    rows = []
    for m in cands:
        c = compare(records, records, m, reference, seed)
        agg = S.aggregate([r for r in records if r["method"] == m and r["outcome"] != "error"])
        row = {"method": m, "episodes": c["episodes"], "success": c["success"]["a"],
               "reference_success": c["success"]["b"], "difference": c["success"]["difference"],
               "difference_ci95": c["success"]["difference_ci95"],
               "mcnemar_exact_p": c["success"]["mcnemar_exact_p"],
               "collisions": agg["collision"], "trapped": agg["trapped"],
               "time_difference_s": c["time_to_goal"]["difference_mean_s"],
               "time_difference_ci95_s": c["time_to_goal"]["difference_ci95_s"],
               "by_type": {}}
        for t in types:
            sub = [r for r in records if world_type(r["world"]) == t]
            ct = compare(sub, sub, m, reference, seed)
            row["by_type"][t] = {"episodes": ct["episodes"], "success": ct["success"]["a"],
                                 "reference_success": ct["success"]["b"],
                                 "difference_ci95": ct["success"]["difference_ci95"]}
        row["bumpiness_mean"] = agg["bumpiness_mean"]
        row["terrain_fraction_success"] = agg["terrain_fraction_success"]
        rows.append(row)
    inf = float("inf")
    rows.sort(key=lambda r: (-r["success"], r["collisions"],
                             r["time_difference_s"] if r["time_difference_s"] is not None else inf))
    for i, r in enumerate(rows):
        r["rank"] = i + 1
    top = rows[0]
    faster = top["time_difference_ci95_s"] is not None and top["time_difference_ci95_s"][1] is not None \
        and top["time_difference_ci95_s"][1] < 0
    better = top["success"] > top["reference_success"] or (top["success"] == top["reference_success"]
                                                           and faster)
    chosen = top["method"] if better else reference
    ref = S.aggregate([r for r in records if r["method"] == reference and r["outcome"] != "error"])
    return {"reference": reference, "rule": RANK_RULE, "types": types, "rows": rows, "chosen": chosen,
            "reference_row": {"success": rows[0]["reference_success"], "episodes": rows[0]["episodes"],
                              "collisions": ref["collision"], "trapped": ref["trapped"],
                              "bumpiness_mean": ref["bumpiness_mean"]}}


def rank_markdown(rk, run_dir):
    types = rk["types"]
    lines = ["# Ranking against %s (%s)" % (rk["reference"], run_dir), "",
             "Each candidate against the reference on the same episodes (world, pair, run, noise seed); "
             "differences are candidate - reference. Rule: %s." % rk["rule"], "",
             "| rank | method | reached goal | %s | collisions | trapped | success difference (95 %%) | p | "
             "time to goal difference [s] (95 %%) | bumpiness [rad/s] |" % " | ".join(types),
             "|---|---|---|%s---|---|---|---|---|---|" % ("---|" * len(types))]
    ref = rk["reference_row"]
    lines.append("| - | %s (reference) | %d/%d | %s | %d | %d | - | - | - | %s |" % (
        rk["reference"], ref["success"], ref["episodes"],
        " | ".join("%d/%d" % (rk["rows"][0]["by_type"][t]["reference_success"],
                              rk["rows"][0]["by_type"][t]["episodes"]) for t in types),
        ref["collisions"], ref["trapped"], _fmt(ref["bumpiness_mean"], 3)))
    for r in rk["rows"]:
        ci, tci = r["difference_ci95"], r["time_difference_ci95_s"] or [None, None]
        lines.append("| %d | %s | %d/%d | %s | %d | %d | %s (%s to %s) | %s | %s (%s to %s) | %s |" % (
            r["rank"], r["method"], r["success"], r["episodes"],
            " | ".join("%d/%d" % (r["by_type"][t]["success"], r["by_type"][t]["episodes"]) for t in types),
            r["collisions"], r["trapped"], _fmt(r["difference"], 3), _fmt(ci[0], 3), _fmt(ci[1], 3),
            _fmt(r["mcnemar_exact_p"], 4), _fmt(r["time_difference_s"], 1), _fmt(tci[0], 1),
            _fmt(tci[1], 1), _fmt(r["bumpiness_mean"], 3)))
    lines += ["", "Chosen: **%s**%s." % (rk["chosen"], " (the reference stays: the top candidate reaches "
                                         "the goal no more often, nor as often and faster)"
                                         if rk["chosen"] == rk["reference"] else "")]
    return "\n".join(lines) + "\n"


def write_rank(run_dir, out_dir, reference, seed=0):
    """rank() of a run directory's records into out_dir/rank.json and rank.md; returns (ranking, markdown)."""
    recs, _ = S.load_records([run_dir])
    if not recs:
        raise CompareError("%s holds no episode records (DIR/records/*.json)" % run_dir)
    rk = rank(recs, reference, seed)
    rk["dir"] = os.path.abspath(run_dir)
    md = rank_markdown(rk, run_dir)
    _write_outputs(out_dir, "rank", rk, md)
    return rk, md


# ------------------------------------------------------------------------------------- recipes over seeds
def parse_recipe(text):
    """'NAME=m1,m2,m3' -> ('NAME', ['m1', 'm2', 'm3']): a recipe and its members, one per training seed; a
    member is a METHOD of the run directories given, or DIR:METHOD, that method of that directory alone
    (the seeds of one recipe often share a method name, each in its own run directory)."""
    name, sep, members = text.partition("=")
    ms = [m.strip() for m in members.split(",") if m.strip()]
    if not sep or not name.strip() or not ms:
        raise CompareError("recipe %r: give NAME=METHOD,METHOD,... or NAME=DIR:METHOD,... (one per training "
                           "seed)" % text)
    if len(set(ms)) != len(ms):
        raise CompareError("recipe %r names a member twice" % text)
    return name.strip(), ms


def member_records(member, records, load=None):
    """The records of one recipe member: METHOD among ``records`` (the run directories given), or DIR:METHOD
    read from DIR (``load``: summary.load_records)."""
    d, sep, m = member.rpartition(":")
    if sep and d:
        if not os.path.isdir(d):
            raise CompareError("member %s: %s is not a directory" % (member, d))
        recs, _ = (load or S.load_records)([d])
        out = [r for r in recs if r["method"] == m]
        have = methods_of(recs)
    else:
        out = [r for r in records if r["method"] == member]
        have = methods_of(records)
    if not out:
        raise CompareError("member %s: no records of method %s (there: %s)"
                           % (member, m if sep and d else member, ", ".join(have) or "none"))
    return out


def compare_seeds(members, recipe_a, recipe_b, seed=0, resamples=BOOTSTRAP_RESAMPLES):
    """Two recipes, each trained with several seeds (``recipe_*``: (name, [member per seed]); ``members``:
    {member: its records, one method's}), on identical episodes: each seed's success, each recipe's mean
    success rate over its seeds with the seeds' sample standard deviation, and the difference of the means
    A - B with a 95 % interval from a hierarchical paired bootstrap (each resample draws the episodes with
    replacement, the same for every member, and each recipe's seeds with replacement), so that the interval
    holds the seed-to-seed spread as well as the episodes'; also how many of the seed pairings (A's seed i
    against B's seed j) A wins, ties and loses. Episodes that ended in error for any member are left out of
    all and listed."""
    (name_a, ms_a), (name_b, ms_b) = recipe_a, recipe_b
    shared = sorted(set(ms_a) & set(ms_b))
    if shared:
        raise CompareError("recipes %s and %s share member(s) %s" % (name_a, name_b, ", ".join(shared)))
    methods = ms_a + ms_b
    missing = [m for m in methods if not members.get(m)]
    if missing:
        raise CompareError("no records of member(s) %s" % ", ".join(missing))
    ref = members[methods[0]]
    for m in methods[1:]:
        match(ref, members[m])      # refuses differing episode sets or episodes
    keyed = {m: {episode_key(r): r for r in members[m]} for m in methods}
    keys = sorted(keyed[methods[0]], key=str)
    errors = [k for k in keys if any(keyed[m][k]["outcome"] == "error" for m in methods)]
    keys = [k for k in keys if k not in errors]
    if not keys:
        raise CompareError("no episode without an error in every member")
    # success matrix: members x episodes
    ok = np.array([[keyed[m][k]["outcome"] == "goal" for k in keys] for m in methods], dtype=float)
    na = len(ms_a)
    rate = ok.mean(axis=1)
    ra, rb = rate[:na], rate[na:]
    diff = float(ra.mean() - rb.mean())
    rng = np.random.default_rng(seed)
    n, nb = len(keys), len(ms_b)
    # each resample's episodes as counts (with replacement, the same for every member): members x resamples
    sub = ok @ rng.multinomial(n, np.full(n, 1.0 / n), size=resamples).T / n
    cols = np.arange(resamples)[:, None]
    sa = sub[rng.integers(0, na, size=(resamples, na)), cols].mean(axis=1)
    sb = sub[na + rng.integers(0, nb, size=(resamples, nb)), cols].mean(axis=1)
    boot = sa - sb
    lo, hi = np.percentile(boot, [2.5, 97.5])
    wins = sum(1 for x in ra for y in rb if x > y)
    ties = sum(1 for x in ra for y in rb if x == y)
    r = S.round_or_none

    def recipe_row(name, ms, rates):
        sd = float(np.std(rates, ddof=1)) if len(rates) > 1 else None
        rows = []
        for m in ms:
            agg = S.aggregate([keyed[m][k] for k in keys])
            rows.append({"member": m, "success": agg["success"], "episodes": n,
                         "collision": agg["collision"], "trapped": agg["trapped"],
                         "distance_mean_m": agg["distance_mean_m"]})
        return {"name": name, "seeds": rows, "mean_success_rate": r(float(np.mean(rates)), 4),
                "seed_std": r(sd, 4), "min_success_rate": r(float(np.min(rates)), 4),
                "max_success_rate": r(float(np.max(rates)), 4)}

    return {"recipe_a": recipe_row(name_a, ms_a, ra), "recipe_b": recipe_row(name_b, ms_b, rb),
            "episodes": n, "excluded_error": [_key_text(k) for k in errors],
            "difference": r(diff, 4), "difference_ci95": [r(float(lo), 4), r(float(hi), 4)],
            "ci_method": "hierarchical paired bootstrap (episodes, then each recipe's seeds, with "
                         "replacement), %d resamples, seed %d" % (resamples, seed),
            "seed_pairings": {"a_wins": wins, "ties": ties, "b_wins": na * nb - wins - ties}}


def seeds_markdown(c):
    a, b, n = c["recipe_a"], c["recipe_b"], c["episodes"]
    lines = ["# Recipes over training seeds: %s (A) vs %s (B)" % (a["name"], b["name"]), "",
             "%d episodes, identical for every member (matched by world, pair, run and noise seed); "
             "differences are A - B." % n, "",
             "| recipe | member (one per seed) | reached goal | collision | trapped |",
             "|---|---|---|---|---|"]
    for rc in (a, b):
        for s in rc["seeds"]:
            lines.append("| %s | %s | %d/%d | %d | %d |"
                         % (rc["name"], s["member"], s["success"], n, s["collision"], s["trapped"]))
    lines += ["", "| recipe | seeds | mean success over seeds | seed std | seed range |",
              "|---|---|---|---|---|"]
    for rc in (a, b):
        lines.append("| %s | %d | %s | %s | %s to %s |" % (
            rc["name"], len(rc["seeds"]), _fmt(rc["mean_success_rate"], 3), _fmt(rc["seed_std"], 3),
            _fmt(rc["min_success_rate"], 3), _fmt(rc["max_success_rate"], 3)))
    p = c["seed_pairings"]
    ci = c["difference_ci95"]
    lines += ["", "Difference of the means, A - B: **%s** (95 %%: %s to %s; %s). Seed pairings: A wins %d, "
              "ties %d, B wins %d." % (_fmt(c["difference"], 3), _fmt(ci[0], 3), _fmt(ci[1], 3),
                                       c["ci_method"], p["a_wins"], p["ties"], p["b_wins"])]
    if c["excluded_error"]:
        lines += ["", "Left out (an error in any method): " + "; ".join(c["excluded_error"])]
    return "\n".join(lines) + "\n"


def write_seeds(dirs, out_dir, recipe_a, recipe_b, seed=0):
    """compare_seeds() of recipes whose members are methods of the run directories ``dirs`` or DIR:METHOD
    (parse_recipe) into out_dir/compare_seeds.json, .md and fig_seeds.png; returns (comparison, markdown).
    The comparison holds the directories and members as given and each member's provenance."""
    from badgr_eval import provenance as P
    recs, _ = S.load_records(dirs) if dirs else ([], {})
    if dirs and not recs:
        raise CompareError("%s hold no episode records (DIR/records/*.json)" % ", ".join(dirs))
    members = {m: member_records(m, recs) for m in recipe_a[1] + recipe_b[1]}
    c = compare_seeds(members, recipe_a, recipe_b, seed)
    c["dirs"] = list(dirs)      # as given, like the members' names (relative names keep machine paths out)
    c["provenance"] = {m: P.merge(rs) for m, rs in members.items()}
    md = seeds_markdown(c)
    _write_outputs(out_dir, "compare_seeds", c, md)
    from badgr_eval import figures
    figures.draw_seeds(c, os.path.join(out_dir, "fig_seeds.png"))
    return c, md
