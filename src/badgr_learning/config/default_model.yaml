# Training config of the shipped default model (src/badgr_planner/models/default/): overrides of
# config/train.yaml for `rosrun badgr_learning train --data DATASET --out RUN --config THIS_FILE`.
# Dataset: the 1 h urban (LIDAR detector) and 1 h off-road (IMU detector) sim collections, exported with
# bumpy_threshold_radps 0.205 (see src/badgr_planner/models/default/README.md).
threads: 1                   # one CPU: the 2-core VM is shared (2 threads is 6x slower when both are busy)
steps: 7000                  # optimiser steps: ~28 min of wall time on the loaded 2-core VM (see the README)
eval_every: 500              # holdout evaluation (all holdout windows: 1505 < eval_max_windows)
checkpoint_every: 500        # checkpoints/last.pt, so a run can be resumed (--resume) at any 500 steps
keep_best: true              # export the weights of the lowest holdout loss (checkpoints/best.pt)
holdout_bags:                # whole bags held out: one urban split and one off-road split
  - sim_2026-12-13-14-56-34_29446_5    # urban, 821 steps, 16 collisions, 463 bumpy
  - sim_2026-12-13-15-15-56_20541_3    # off-road, 684 steps, 32 collisions, 237 bumpy
progress: false              # no tqdm bar in the log
