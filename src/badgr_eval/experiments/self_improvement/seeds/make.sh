#!/bin/bash
# The recipe comparisons over training seeds in this folder, from the committed records (no episodes run):
#   bash $(rospack find badgr_eval)/experiments/self_improvement/seeds/make.sh
# reported_A_B/: recipe A against recipe B on the reported pairs (target.yaml), one member per training
# seed: seed 0 from archive/self_improvement_seed0_bf16 (its committed models rerun on the AVX512-BF16 VM of
# seeds 1 and 2), seeds 1 and 2 from self_improvement_seed{1,2}.
# validation_A_B/: the same on validation.yaml's pairs, every member from one validation folder, once it is
# committed (archive/self_improvement_validation_3seeds).
# Each holds compare_seeds.json, compare_seeds.md and fig_seeds.png (rosrun badgr_eval compare_seeds).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
results="$here/../../results"
cd "$results"   # members are named relative to results/, so the committed files hold no machine path
seeds() {  # seeds RECIPE_A RECIPE_B: the reported pairs
  local a="$1" b="$2"
  rosrun badgr_eval compare_seeds --out "$here/reported_${a}_$b" \
    --a "$a=archive/self_improvement_seed0_bf16:$a,self_improvement_seed1:$a,self_improvement_seed2:$a" \
    --b "$b=archive/self_improvement_seed0_bf16:$b,self_improvement_seed1:$b,self_improvement_seed2:$b"
}
seeds finetuned zero_shot
seeds target_only zero_shot
seeds finetuned target_only
val=archive/self_improvement_validation_3seeds
if [ -d "$val/records" ]; then
  rosrun badgr_eval compare_seeds "$val" --out "$here/validation_finetuned_target_only" \
    --a finetuned=finetuned,finetuned_seed1,finetuned_seed2 \
    --b target_only=target_only,target_only_seed1,target_only_seed2
fi
