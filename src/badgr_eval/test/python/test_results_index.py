"""The committed results: one canonical folder per committed experiment (and the self-improvement one, and
one per further training seed of it) beside archive/, each summary with a provenance block, and
results/README.md's index row of each folder giving its summary's episode count and commit."""
import glob
import json
import os
import re

EXP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "experiments")
RES = os.path.join(EXP, "results")
# self_improvement_seedN: the same experiment, training seed N (`SEED=N rosrun badgr_eval self_improvement`)
CANONICAL = sorted([os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(EXP, "*.yaml"))]
                   + ["self_improvement"]
                   + [os.path.basename(p) for p in glob.glob(os.path.join(RES, "self_improvement_seed[1-9]*"))
                      if re.match(r"^self_improvement_seed[1-9][0-9]*$", os.path.basename(p))])


def summary(name):
    with open(os.path.join(RES, name, "summary.json")) as f:
        return json.load(f)


def index_rows():
    rows = {}
    with open(os.path.join(RES, "README.md")) as f:
        for line in f:
            m = re.match(r"^\| \[(\w+)\]\(\w+/summary\.md\) \|(.*)\|$", line.strip())
            if m:
                rows[m.group(1)] = [c.strip() for c in m.group(2).split("|")]
    return rows


def test_results_hold_the_canonical_folders_and_the_archive():
    dirs = sorted(d for d in os.listdir(RES) if os.path.isdir(os.path.join(RES, d)))
    assert dirs == sorted(CANONICAL + ["archive"])


def test_every_canonical_summary_says_what_made_it():
    for name in CANONICAL:
        p = summary(name)["provenance"]
        commits = [g["commit"] for g in p["git"]["mixed"]] if "mixed" in p["git"] else [p["git"]["commit"]]
        assert all(re.match(r"^[0-9a-f]{40}$", c) for c in commits), name
        assert p["lockstep"] in (True, False) and "latency_s" in p and p["cpu"]["cores"], name
        assert set(p["methods"]) == set(summary(name)["methods"]), name
        for m in p["methods"].values():
            assert "model_sha256" in m and "planner" in m, (name, m)


def test_the_index_row_of_each_folder_matches_its_summary():
    rows = index_rows()
    assert sorted(rows) == CANONICAL
    for name, (yaml_cell, _model, commit, _date, episodes, _headline) in rows.items():
        s = summary(name)
        assert int(episodes) == s["episodes"], name
        p = s["provenance"]["git"]
        first = (p["mixed"][0] if "mixed" in p else p)["commit"]
        assert commit.split(";")[0].strip() == first[:7], name
        assert os.path.isfile(os.path.join(EXP, yaml_cell.strip("`"))), name
