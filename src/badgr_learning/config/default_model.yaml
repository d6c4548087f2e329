# Training config of the shipped default model (src/badgr_planner/models/default/): overrides of
# config/train.yaml for `rosrun badgr_learning train --data DATASET --out RUN --config THIS_FILE`.
# Dataset: the 1 h urban (LIDAR detector) and 1 h off-road (IMU detector) sim collections, exported with
# bumpy_threshold_radps 0.205 (see src/badgr_planner/models/default/README.md).
threads: 2                   # both cores of the (otherwise idle) 2-core VM: ~750 windows/s
steps: 6000                  # optimiser steps: 4.5 min of wall time on the idle 2-core VM
eval_every: 1000             # holdout evaluation (all holdout windows: 1505 < eval_max_windows)
checkpoint_every: 1000       # checkpoints/last.pt, so a run can be resumed (--resume)
l2_kernel: 0.0               # no L2: with 1e-2 (the original code's) and Adam, the action path (act1/act2)
                             # decayed to constant features and the model ignored the actions (measured:
                             # predicted y identical for angular -1 and +1 rad/s after 7000 steps)
keep_best: true              # export the weights of the lowest holdout loss (checkpoints/best.pt)
holdout_bags:                # whole bags held out: one urban split and one off-road split
  - sim_2026-12-13-14-56-34_29446_5    # urban, 821 steps, 16 collisions, 463 bumpy
  - sim_2026-12-13-15-15-56_20541_3    # off-road, 684 steps, 32 collisions, 237 bumpy
progress: false              # no tqdm bar in the log
