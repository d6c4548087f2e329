"""One figure per world like the paper's Figs. 5 and 7: the map from above, every run's path (one colour per
start/goal pair), a marker per outcome at the path's end, the goal circles; one panel per method. And one
figure of the methods side by side like the paper's self-improvement figure (Fig. 8): success with its
Wilson interval and the distance travelled; and that figure for two recipes over their training seeds
(compare_seeds)."""
import os

MARKERS = {"goal": ("o", "success"), "collision": ("X", "collision"), "trapped": ("s", "trapped"),
           "timeout": ("v", "timeout"), "error": ("D", "error")}
COLOURS = ["#1f77b4", "#d62728", "#9467bd", "#ff7f0e", "#17becf", "#e377c2", "#8c564b", "#bcbd22"]


def draw_world(world, records, path, goal_radius_m=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from badgr_sim import render
    shown = dict(world, start={"x": 1e6, "y": 1e6, "yaw": 0.0})   # no arrow at the world's own start pose
    img = render.top_down_map(shown, px_per_m=8)
    sx, sy = world["size_m"]
    extent = (-sx / 2, sx / 2, -sy / 2, sy / 2)
    methods = []
    for r in records:
        if r["method"] not in methods:
            methods.append(r["method"])
    n = len(methods)
    fig, axes = plt.subplots(1, n, figsize=(4.6 * n, 4.9), squeeze=False)
    for ax, m in zip(axes[0], methods):
        ax.imshow(img, extent=extent, origin="upper", interpolation="nearest")
        recs = [r for r in records if r["method"] == m]
        ok = sum(1 for r in recs if r["outcome"] == "goal")
        for r in recs:
            c = COLOURS[r["pair"] % len(COLOURS)]
            p = r.get("path") or []
            if p:
                xs, ys = zip(*p)
                ax.plot(xs, ys, "-", color=c, lw=1.3, alpha=0.85)
                mk = MARKERS.get(r["outcome"], ("D", ""))[0]
                ax.plot(xs[-1], ys[-1], mk, color=c, mec="k", mew=0.6, ms=6.5)
        for pair in sorted({r["pair"] for r in recs}):
            r = next(x for x in recs if x["pair"] == pair)
            c = COLOURS[pair % len(COLOURS)]
            rad = goal_radius_m or r.get("goal_radius_m", 2.0)
            ax.add_patch(plt.Circle((r["goal"]["x"], r["goal"]["y"]), rad, fill=False, color=c, lw=1.6))
            ax.plot(r["goal"]["x"], r["goal"]["y"], "*", color=c, mec="k", mew=0.5, ms=10)
            ax.plot(r["start"]["x"], r["start"]["y"], "^", color=c, mec="k", mew=0.5, ms=7)
        ax.set_title("%s: %d/%d reached" % (m, ok, len(recs)), fontsize=10)
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_xlabel("x east [m]")
        ax.set_aspect("equal")
    axes[0][0].set_ylabel("y north [m]")
    handles = [Line2D([], [], ls="", marker=mk, color="w", mec="k", label=lab)
               for mk, lab in MARKERS.values()]
    handles += [Line2D([], [], ls="", marker="^", color="w", mec="k", label="start"),
                Line2D([], [], ls="", marker="*", color="w", mec="k", ms=10, label="goal (circle: radius)")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle(records[0]["world"] if records else "", fontsize=11)
    fig.tight_layout(rect=(0, 0.12, 1, 0.97))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def draw_all(records, world_files, out_dir):
    """fig_<world>.png in out_dir for every world of the records whose world YAML is known."""
    from badgr_sim import world as W
    out = []
    for name in sorted({r["world"] for r in records}):
        if name not in world_files:
            continue
        world = W.load(world_files[name])
        recs = [r for r in records if r["world"] == name]
        out.append(draw_world(world, recs, os.path.join(out_dir, "fig_%s.png" % name)))
    return out


def draw_methods(methods, path):
    """fig_methods.png: per method (summary.aggregate's dicts, in order) the success rate with its Wilson
    95 % interval, and the mean distance travelled over all runs (+- sample std)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(methods)
    xs = range(len(names))
    fig, (a, b) = plt.subplots(1, 2, figsize=(max(6.0, 1.6 * len(names) + 2.5), 3.6))
    rate = [methods[m]["success"] / methods[m]["n"] if methods[m]["n"] else 0.0 for m in names]
    lo = [r - methods[m]["success_wilson95"][0] for r, m in zip(rate, names)]
    hi = [methods[m]["success_wilson95"][1] - r for r, m in zip(rate, names)]
    a.bar(xs, rate, yerr=[lo, hi], capsize=4, color=COLOURS[0])
    for x, m, r in zip(xs, names, rate):
        a.text(x, r + 0.02, "%d/%d" % (methods[m]["success"], methods[m]["n"]), ha="center", fontsize=8)
    a.set_ylim(0, 1.05)
    a.set_ylabel("reached goal (Wilson 95 %)")
    dist = [methods[m].get("distance_mean_m") or 0.0 for m in names]
    err = [methods[m].get("distance_std_m") or 0.0 for m in names]
    b.bar(xs, dist, yerr=err, capsize=4, color=COLOURS[3])
    b.set_ylabel("distance travelled, all runs [m]")
    for ax in (a, b):
        ax.set_xticks(list(xs))
        ax.set_xticklabels(names, rotation=20, ha="right", fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def draw_seeds(c, path):
    """fig_seeds.png of a compare_seeds comparison: per recipe its mean success rate over the seeds (the bar,
    +- the seeds' sample std) with each seed's rate (the dots), and each seed's mean distance travelled over
    all runs with the recipe's mean."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    recipes = [c["recipe_a"], c["recipe_b"]]
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.0, 3.6))
    for x, rc in enumerate(recipes):
        rates = [s["success"] / s["episodes"] for s in rc["seeds"]]
        dists = [s.get("distance_mean_m") or 0.0 for s in rc["seeds"]]
        # the seeds' dots right of the bar's centre, clear of its error bar; the mean's label above both
        jitter = [x + 0.12 + 0.08 * k for k in range(len(rates))]
        sd = rc["seed_std"] or 0.0
        a.bar(x, rc["mean_success_rate"], yerr=sd, capsize=4, color=COLOURS[x], alpha=0.55)
        a.plot(jitter, rates, "o", color="k", ms=5)
        top = max(max(rates), rc["mean_success_rate"] + sd)
        a.text(x, min(1.0, top) + 0.04, "%.2f" % rc["mean_success_rate"], ha="center", fontsize=8)
        b.bar(x, sum(dists) / len(dists), color=COLOURS[x], alpha=0.55)
        b.plot(jitter, dists, "o", color="k", ms=5)
    a.set_ylim(0, 1.1)
    a.set_ylabel("reached goal: seeds (dots), mean +- sd")
    b.set_ylabel("distance travelled, all runs [m]")
    for ax in (a, b):
        ax.set_xticks([0, 1])
        ax.set_xticklabels(["%s (%d seeds)" % (rc["name"], len(rc["seeds"])) for rc in recipes], fontsize=8)
    fig.suptitle("%d episodes per seed; A - B %.3f (95 %%: %.3f to %.3f)" % (
        c["episodes"], c["difference"], c["difference_ci95"][0], c["difference_ci95"][1]), fontsize=9)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path
