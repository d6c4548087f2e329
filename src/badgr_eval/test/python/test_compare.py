"""compare (badgr_eval.compare, `rosrun badgr_eval compare`): episodes matched by world, pair, run and noise
seed; the paired success difference with Newcombe's interval and McNemar's exact p, the paired time to goal
with a seeded bootstrap; refusals; on a tiny synthetic run with known counts."""
import json
import os

import pytest

from badgr_eval import cli
from badgr_eval import compare as C

# 12 episodes (world w, pairs 0-3 x runs 0-2): both reach the goal in 3, only A in 7, only B in 1, neither 1
PATTERN = [(True, True)] * 3 + [(True, False)] * 7 + [(False, True)] + [(False, False)]


def rec(method, i, reached, ttg=None, outcome=None):
    pair, run = divmod(i, 3)
    return {"episode": "w_p%02d_%s_r%02d" % (pair, method, run), "method": method, "world": "w",
            "world_digest": "d", "pair": pair, "run": run, "noise_seed": 1000 * run + 1,
            "start": {"x": float(pair), "y": 0.0, "yaw": 0.0}, "goal": {"x": 20.0, "y": float(pair)},
            "outcome": outcome or ("goal" if reached else "collision"),
            "time_to_goal_s": ttg if reached else None}


def run_pair(ttg_a=(30.0, 32.0, 34.0), ttg_b=(33.0, 35.0, 37.0)):
    """Records of methods a and b on PATTERN; the 3 episodes both reached take ttg_a / ttg_b seconds."""
    a, b = [], []
    for i, (ra, rb) in enumerate(PATTERN):
        a.append(rec("a", i, ra, ttg_a[i] if i < 3 else 40.0))
        b.append(rec("b", i, rb, ttg_b[i] if i < 3 else 41.0))
    return a, b


def write_dir(path, records):
    os.makedirs(os.path.join(str(path), "records"))
    for r in records:
        with open(os.path.join(str(path), "records", r["episode"] + ".json"), "w") as f:
            json.dump(r, f)
    return str(path)


def test_mcnemar_exact_of_7_against_1_discordant_pairs():
    # p = 2 * sum_{k<=1} C(8,k) / 2^8 = 2 * (1 + 8) / 256 = 0.0703125
    assert C.mcnemar_exact(7, 1) == pytest.approx(0.0703125, abs=1e-12)
    assert C.mcnemar_exact(1, 7) == pytest.approx(0.0703125, abs=1e-12)
    assert C.mcnemar_exact(4, 4) == 1.0 and C.mcnemar_exact(0, 0) == 1.0
    # 5 vs 0: 2 * C(5,0) / 2^5 = 0.0625
    assert C.mcnemar_exact(5, 0) == pytest.approx(0.0625, abs=1e-12)


def test_newcombe_interval_against_the_published_example_and_by_hand():
    # Newcombe (1998), Stat. Med. 17:2635, example (a): 36 both, 12 only A, 2 only B, 0 neither:
    # D = 10/50 = 0.2, method 10: 0.0569 to 0.3404
    lo, hi = C.newcombe_paired(36, 12, 2, 0)
    assert lo == pytest.approx(0.0569, abs=1e-4) and hi == pytest.approx(0.3404, abs=1e-4)
    # 5 pairs, all only A (phi 0: an empty margin): Wilson(5/5) lo = 5 / (5 + z^2) = 5 / 8.8415 = 0.5655,
    # Wilson(0/5) hi = 1 - 0.5655 = 0.4345; lo = 1 - sqrt(0.4345^2 + 0.4345^2) = 1 - 0.6145 = 0.3855, hi = 1
    lo, hi = C.newcombe_paired(0, 5, 0, 0)
    assert lo == pytest.approx(0.3855, abs=1e-4) and hi == 1.0
    assert C.newcombe_paired(0, 0, 0, 0) == (-1.0, 1.0)


def test_paired_bootstrap_is_seeded_and_exact_for_equal_differences():
    assert C.paired_bootstrap_mean([-3.0, -3.0, -3.0]) == (-3.0, -3.0, -3.0)
    assert C.paired_bootstrap_mean([]) is None
    m, lo, hi = C.paired_bootstrap_mean([1.0, 2.0, 3.0, 4.0], seed=5)
    # mean 2.5; the mean's standard error sqrt(1.25 / 4) = 0.559, so about 2.5 -+ 1.96 * 0.559 = 1.4 .. 3.6
    assert m == 2.5 and lo == pytest.approx(1.4, abs=0.3) and hi == pytest.approx(3.6, abs=0.3)
    assert C.paired_bootstrap_mean([1.0, 2.0, 3.0, 4.0], seed=5) == (m, lo, hi)


def test_compare_counts_of_a_tiny_run():
    a, b = run_pair()
    c = C.compare(a, b)
    assert (c["method_a"], c["method_b"], c["episodes"]) == ("a", "b", 12)
    s = c["success"]
    assert (s["a"], s["b"], s["both"], s["only_a"], s["only_b"], s["neither"]) == (10, 4, 3, 7, 1, 1)
    assert s["difference"] == 0.5                        # (7 - 1) / 12
    assert s["mcnemar_exact_p"] == 0.0703
    assert s["difference_ci95"][0] < 0.5 < s["difference_ci95"][1]
    t = c["time_to_goal"]
    # both reached in 3: A 30, 32, 34 (mean 32), B 33, 35, 37 (mean 35): every difference -3 s
    assert t["episodes_both_reached"] == 3 and (t["a_mean_s"], t["b_mean_s"]) == (32.0, 35.0)
    assert t["difference_mean_s"] == -3.0 and t["difference_ci95_s"] == [-3.0, -3.0]


def test_episodes_ending_in_error_are_left_out_of_both_sides():
    a, b = run_pair()
    b[11] = rec("b", 11, False, outcome="error")         # the "neither" episode
    c = C.compare(a, b)
    assert c["episodes"] == 11 and c["success"]["neither"] == 0
    assert c["excluded_error"] == ["w pair 3 run 2 seed 2001"]


def test_refuses_different_episode_sets_and_different_episodes():
    a, b = run_pair()
    with pytest.raises(C.CompareError, match="episode sets differ: 1 only in A .w pair 3 run 2"):
        C.compare(a, b[:-1])
    b[0] = dict(b[0], goal={"x": 21.0, "y": 0.0})
    with pytest.raises(C.CompareError, match="start or goal differs"):
        C.compare(a, b)
    b[0] = dict(b[0], world_digest="other")
    with pytest.raises(C.CompareError, match="the world differs"):
        C.compare(a, b)


def test_method_choice_of_a_directory_with_several_methods():
    a, b = run_pair()
    both = a + b
    with pytest.raises(C.CompareError, match="DIR_A holds methods a, b: name one with --method-a"):
        C.compare(both, both)
    c = C.compare(both, both, method_a="a", method_b="b")          # two methods of one run
    assert c["success"]["only_a"] == 7
    c = C.compare(both, b, method_a="b")                           # B's only method
    assert c["method_b"] == "b" and c["success"]["only_a"] == 0
    c = C.compare(a, both)                                         # B: the name A's only method has
    assert c["method_b"] == "a" and c["success"]["difference"] == 0.0
    with pytest.raises(C.CompareError, match="DIR_B has no method 'x'"):
        C.compare(a, both, method_b="x")
    with pytest.raises(C.CompareError, match="DIR_A holds no episode records"):
        C.compare([], b)


def test_command_writes_compare_json_and_md(tmp_path, capsys):
    a, b = run_pair()
    da, db = write_dir(tmp_path / "cand", a), write_dir(tmp_path / "ref", b)
    assert cli.compare_main([da, db, "--out", str(tmp_path / "out")]) == 0
    c = json.load(open(str(tmp_path / "out" / "compare.json")))
    assert c["success"]["mcnemar_exact_p"] == 0.0703 and c["dir_b"] == db
    assert c["provenance_a"]["records_without_provenance"] == 12
    md = open(str(tmp_path / "out" / "compare.md")).read()
    assert "| A - B (95 % interval) |" in md and "| reached goal | 10/12 | 4/12 | 0.500 (" in md
    assert "0.0703 (McNemar exact; 7 only A, 1 only B)" in md
    assert md in capsys.readouterr().out
    # default --out: DIR_A
    assert cli.compare_main([da, db]) == 0 and os.path.isfile(os.path.join(da, "compare.md"))


def test_command_refuses_with_one_line_and_exit_2(tmp_path, capsys):
    a, b = run_pair()
    da, db = write_dir(tmp_path / "cand", a), write_dir(tmp_path / "ref", b[:-2])
    assert cli.compare_main([da, db]) == 2
    assert "badgr_eval compare: error: the episode sets differ: 2 only in A" in capsys.readouterr().err
    assert cli.compare_main([da, str(tmp_path / "none")]) == 2
    (tmp_path / "empty").mkdir()
    assert cli.compare_main([da, str(tmp_path / "empty")]) == 2
    assert "empty holds no episode records" in capsys.readouterr().err


def _typed(method, outcomes, ttg=30.0):
    """Records of one method on 12 episodes: urban_103 (episodes 0-5) and offroad_dense_103 (6-11), pairs
    0-1 x runs 0-2 each; outcomes[i] its end ('goal', 'collision', 'trapped'), ttg its time to goal."""
    out = []
    for i, o in enumerate(outcomes):
        world = "urban_103" if i < 6 else "offroad_dense_103"
        pair, run = divmod(i % 6, 3)
        out.append({"episode": "%s__p%02d__%s__r%02d" % (world, pair, method, run), "method": method,
                    "world": world, "world_digest": world, "pair": pair, "run": run,
                    "noise_seed": 1000 * run + 1, "start": {"x": float(pair)}, "goal": {"x": 20.0},
                    "outcome": o,
                    "time_to_goal_s": (ttg(i) if callable(ttg) else ttg) if o == "goal" else None,
                    "bumpiness_mean_radps": 0.1 if o == "goal" else None})
    return out


G, X, T = "goal", "collision", "trapped"


def test_rank_orders_by_success_then_collisions_and_chooses_by_the_declared_rule(tmp_path, capsys):
    ref = _typed("badgr", [G] * 6 + [X, X, X, T, T, T])              # 6/12: urban only
    a = _typed("a", [G] * 6 + [G, G, G, X, X, X])                    # 9/12, 3 collisions
    b = _typed("b", [G] * 6 + [G, G, G, X, T, T])                    # 9/12, 1 collision: above a
    c = _typed("c", [G] * 6 + [X] * 6, ttg=25.0)                     # 6/12, 5 s faster where both arrive
    rk = C.rank(ref + a + b + c, "badgr")
    assert [(r["rank"], r["method"], r["success"], r["collisions"], r["trapped"]) for r in rk["rows"]] == [
        (1, "b", 9, 1, 2), (2, "a", 9, 3, 0), (3, "c", 6, 6, 0)]
    top = rk["rows"][0]
    assert top["difference"] == 0.25 and top["reference_success"] == 6          # (3 - 0) / 12
    assert top["by_type"] == {
        "offroad_dense": {"episodes": 6, "success": 3, "reference_success": 0,
                          "difference_ci95": top["by_type"]["offroad_dense"]["difference_ci95"]},
        "urban": {"episodes": 6, "success": 6, "reference_success": 6,
                  "difference_ci95": top["by_type"]["urban"]["difference_ci95"]}}
    assert rk["rows"][2]["time_difference_s"] == -5.0 and rk["chosen"] == "b"
    assert C.world_type("offroad_dense_103") == "offroad_dense" and C.world_type("paved_v") == "paved_v"
    # equal success: chosen only when faster with the whole interval below 0; else the reference stays
    assert C.rank(ref + c, "badgr")["chosen"] == "c"
    same = _typed("same", [G] * 6 + [X] * 6, ttg=lambda i: 30.0 + (1.0 if i % 2 else -1.0))
    assert C.rank(ref + same, "badgr")["chosen"] == "badgr"
    # the command: rank.json and rank.md beside the records; refusals in one line, exit 2
    d = write_dir(tmp_path / "run", ref + a + b + c)
    assert cli.rank_main([d]) == 0
    md = open(os.path.join(d, "rank.md")).read()
    assert "| - | badgr (reference) | 6/12 | 0/6 | 6/6 | 3 | 3 |" in md
    assert "| 1 | b | 9/12 | 3/6 | 6/6 | 1 | 2 | 0.250 (" in md and "Chosen: **b**." in md
    assert json.load(open(os.path.join(d, "rank.json")))["chosen"] == "b"
    assert md in capsys.readouterr().out
    assert cli.rank_main([d, "--reference", "lidar"]) == 2
    assert "badgr_eval rank: error: no method 'lidar' among a, b, badgr, c" in capsys.readouterr().err
    assert cli.rank_main([write_dir(tmp_path / "alone", ref)]) == 2
    assert "only the reference 'badgr': nothing to rank" in capsys.readouterr().err


# ---------------------------------------------------------------------------------- recipes over seeds
def _seeded(method, successes, n=12):
    """Records of one method on the 12 episodes of rec(): the first ``successes`` reach the goal, the
    others collide."""
    return [rec(method, i, i < successes) for i in range(n)]


def _members(**counts):
    return {m: _seeded(m, k) for m, k in counts.items()}


def test_recipes_over_seeds_by_hand():
    # A: 3 seeds at 8, 6 and 7 of 12; B: 2 seeds at 3 and 6 of 12
    ms = _members(a0=8, a1=6, a2=7, b0=3, b1=6)
    c = C.compare_seeds(ms, ("A", ["a0", "a1", "a2"]), ("B", ["b0", "b1"]))
    a, b = c["recipe_a"], c["recipe_b"]
    assert [s["success"] for s in a["seeds"]] == [8, 6, 7]
    assert [s["collision"] for s in a["seeds"]] == [4, 6, 5]
    assert a["mean_success_rate"] == pytest.approx(7 / 12, abs=1e-4)
    assert a["seed_std"] == pytest.approx(1 / 12, abs=1e-4)            # rates 8/12, 6/12, 7/12: sd 1/12
    assert b["mean_success_rate"] == pytest.approx(4.5 / 12, abs=1e-4)
    assert b["seed_std"] == pytest.approx(1.5 * 2 ** 0.5 / 12, abs=1e-4)
    assert (b["min_success_rate"], b["max_success_rate"]) == (0.25, 0.5)
    assert c["difference"] == pytest.approx(2.5 / 12, abs=1e-4)
    lo, hi = c["difference_ci95"]
    assert lo < c["difference"] < hi
    # pairings: 8 beats 3 and 6; 6 beats 3 and ties 6; 7 beats 3 and 6
    assert c["seed_pairings"] == {"a_wins": 5, "ties": 1, "b_wins": 0}
    assert C.compare_seeds(ms, ("A", ["a0", "a1", "a2"]), ("B", ["b0", "b1"])) == c      # seeded
    assert C.compare_seeds(ms, ("A", ["a0", "a1", "a2"]), ("B", ["b0", "b1"]), seed=1) != c


def test_the_interval_holds_the_seed_spread():
    # B's two seeds reach every goal; A's seeds reach all and none. Whatever the episodes drawn, a resample
    # of A's seeds is {all, all} (p 1/4, difference 0), {none, none} (1/4, -1) or mixed (1/2, -0.5)
    c = C.compare_seeds(_members(a0=12, a1=0, b0=12, b1=12), ("A", ["a0", "a1"]), ("B", ["b0", "b1"]))
    assert c["difference"] == -0.5 and c["difference_ci95"] == [-1.0, 0.0]
    # one seed each, every episode apart: no spread at all
    c = C.compare_seeds(_members(a0=12, b0=0), ("A", ["a0"]), ("B", ["b0"]))
    assert c["difference"] == 1.0 and c["difference_ci95"] == [1.0, 1.0] and c["recipe_a"]["seed_std"] is None


def test_recipes_over_seeds_leave_out_errors_and_refuse_what_cannot_be_compared():
    ms = _members(a0=12, b0=0)
    ms["a0"][0] = dict(ms["a0"][0], outcome="error")
    c = C.compare_seeds(ms, ("A", ["a0"]), ("B", ["b0"]))
    assert c["episodes"] == 11 and c["excluded_error"] == ["w pair 0 run 0 seed 1"]
    with pytest.raises(C.CompareError, match="no records of member"):
        C.compare_seeds(ms, ("A", ["a0", "a9"]), ("B", ["b0"]))
    with pytest.raises(C.CompareError, match="share member"):
        C.compare_seeds(ms, ("A", ["a0"]), ("B", ["a0"]))
    with pytest.raises(C.CompareError, match="the episode sets differ"):
        C.compare_seeds(dict(ms, b0=ms["b0"][:-1]), ("A", ["a0"]), ("B", ["b0"]))
    for bad in ("A", "A=", "=a0", "A=a0,a0"):
        with pytest.raises(C.CompareError):
            C.parse_recipe(bad)
    assert C.parse_recipe("ft=a0, d/s1:a") == ("ft", ["a0", "d/s1:a"])


def test_compare_seeds_command_merges_directories(tmp_path, capsys):
    d1 = write_dir(tmp_path / "s0", _seeded("a0", 8) + _seeded("b0", 3))
    d2 = write_dir(tmp_path / "s1", _seeded("a1", 6) + _seeded("b1", 6))
    out = str(tmp_path / "o")
    assert cli.compare_seeds_main([d1, d2, "--a", "A=a0,a1", "--b", "B=b0,b1", "--out", out]) == 0
    c = json.load(open(str(tmp_path / "o" / "compare_seeds.json")))
    assert c["difference"] == pytest.approx(2.5 / 12, abs=1e-4)
    assert set(c["provenance"]) == {"a0", "a1", "b0", "b1"}
    md = open(str(tmp_path / "o" / "compare_seeds.md")).read()
    assert "| A | a0 | 8/12 | 4 | 0 |" in md and "| B | 2 | 0.375 | 0.177 | 0.250 to 0.500 |" in md
    assert "Seed pairings: A wins 3, ties 1, B wins 0." in md and md in capsys.readouterr().out
    assert cli.compare_seeds_main([d1, "--a", "A=a0,a1", "--b", "B=b0"]) == 2
    err = capsys.readouterr().err
    assert "compare_seeds: error: member a1: no records of method a1 (there: a0, b0)" in err


def test_compare_seeds_of_one_method_name_in_several_directories(tmp_path, capsys):
    # each seed's run directory holds the recipe's models under the same names, as self_improvement's do
    dirs = [write_dir(tmp_path / ("seed%d" % k), _seeded("finetuned", f) + _seeded("target_only", t))
            for k, (f, t) in enumerate([(8, 1), (10, 12), (7, 2)])]
    ft = "ft=" + ",".join("%s:finetuned" % d for d in dirs)
    to = "to=" + ",".join("%s:target_only" % d for d in dirs)
    out = str(tmp_path / "o")
    assert cli.compare_seeds_main(["--a", ft, "--b", to, "--out", out]) == 0
    c = json.load(open(os.path.join(out, "compare_seeds.json")))
    assert os.path.getsize(os.path.join(out, "fig_seeds.png")) > 1000
    assert [s["success"] for s in c["recipe_a"]["seeds"]] == [8, 10, 7]
    assert [s["success"] for s in c["recipe_b"]["seeds"]] == [1, 12, 2]
    assert c["difference"] == pytest.approx((25 - 15) / 36, abs=1e-4)
    assert c["seed_pairings"] == {"a_wins": 6, "ties": 0, "b_wins": 3}
    capsys.readouterr()
    assert cli.compare_seeds_main(["--a", ft, "--b", to]) == 2
    assert "--out is required" in capsys.readouterr().err
    assert cli.compare_seeds_main(["--a", "ft=%s:nothing" % dirs[0], "--b", to, "--out", out]) == 2
    assert "no records of method nothing (there: finetuned, target_only)" in capsys.readouterr().err
    assert cli.compare_seeds_main(["--a", "ft=%s/none:finetuned" % dirs[0], "--b", to, "--out", out]) == 2
    assert "is not a directory" in capsys.readouterr().err
