#!/bin/bash
# The bumpy term's weight on the second validation set (candidates/val_alpha_bumpy.yaml: urban and
# offroad_dense seeds 106-107, 64 episodes per method), from the committed records (no episodes run):
#   bash $(rospack find badgr_eval)/experiments/results/archive/val_alpha_bumpy/make.sh
# by_type.md: per method and world type, successes, outcomes and urban bumpiness, for this set and for the
# first one (val_goal_term's seeds 103-104, archive/val_goal_term_s15_alpha_bumpy);
# compare_*/: a weight against alpha_bumpy 1 on identical episodes, per model (the shipped model: badgr*;
# the default recipe's rebuild, models/recipe_default: recipe*), and compare_b1_b0 the default against no
# bumpy cost; pooled_*/: the same for the shipped model over both sets (128 episodes);
# seeds_bumpy2_bumpy1/: alpha_bumpy 2 against 1 over the two training seeds (compare_seeds).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here/.."   # run directories are named relative to archive/, so the committed files hold no machine path
ab=val_alpha_bumpy
gt=val_goal_term_s15_alpha_bumpy
cmp() {  # cmp OUT DIR METHOD_A METHOD_B
  rosrun badgr_eval compare "$2" "$2" --method-a "$3" --method-b "$4" --out "$ab/$1" >/dev/null
  python3 -m badgr_eval.scrub "$ab/$1" --map "$(readlink -f "$2")=$2" >/dev/null   # compare writes it absolute
}
cmp compare_b2_b1 "$ab" badgr_bumpy2 badgr
cmp compare_b3_b1 "$ab" badgr_bumpy3 badgr
cmp compare_recipe_b2_b1 "$ab" recipe_bumpy2 recipe
cmp compare_b1_b0 "$ab" badgr badgr_no_bumpy
# both validation sets in one run directory (records are matched by world, so the two do not collide)
pooled="$(mktemp -d)"
trap 'rm -rf "$pooled"' EXIT
mkdir "$pooled/records"
for m in badgr badgr_bumpy2 badgr_bumpy3 badgr_no_bumpy; do
  cp "$ab"/records/*__"$m"__r*.json "$gt"/records/*__"$m"__r*.json "$pooled/records/"
done
pool() {  # pool OUT METHOD_A METHOD_B
  rosrun badgr_eval compare "$pooled" "$pooled" --method-a "$2" --method-b "$3" --out "$ab/$1" >/dev/null
  python3 -m badgr_eval.scrub "$ab/$1" --map "$pooled=$ab+$gt" >/dev/null
}
pool pooled_b2_b1 badgr_bumpy2 badgr
pool pooled_b3_b1 badgr_bumpy3 badgr
pool pooled_b1_b0 badgr badgr_no_bumpy
rosrun badgr_eval compare_seeds "$ab" --out "$ab/seeds_bumpy2_bumpy1" \
  --a bumpy2=badgr_bumpy2,recipe_bumpy2 --b bumpy1=badgr,recipe >/dev/null
python3 - "$ab/by_type.md" "$ab" "$gt" <<'PY'
import collections, glob, json, os, sys
out, dirs = sys.argv[1], sys.argv[2:]
count = collections.defaultdict(collections.Counter)
bumpy = collections.defaultdict(list)
for d in dirs:
    for f in glob.glob(os.path.join(d, "records", "*.json")):
        r = json.load(open(f))
        key = (d, r["method"], r["world_source"]["type"])
        count[key]["n"] += 1
        count[key][r["outcome"]] += 1
        if r["outcome"] == "goal" and r.get("bumpiness_mean_radps") is not None:
            bumpy[key].append(r["bumpiness_mean_radps"])
with open(out, "w") as f:
    f.write("| validation set | method | world type | reached goal | collision / trapped / timeout "
            "| bumpiness, successful [rad/s] |\n|---|---|---|---|---|---|\n")
    for key in sorted(count):
        c, b = count[key], bumpy[key]
        f.write("| %s | %s | %s | %d/%d | %d / %d / %d | %s |\n" % (
            key[0], key[1], key[2], c["goal"], c["n"], c["collision"], c["trapped"], c["timeout"],
            "%.3f" % (sum(b) / len(b)) if b else "-"))
PY
echo "val_alpha_bumpy/make.sh: by_type.md, compare_*, pooled_*, seeds_bumpy2_bumpy1 written"
