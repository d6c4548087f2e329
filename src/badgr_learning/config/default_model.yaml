# Training config of the shipped default model (src/badgr_planner/models/default/): overrides of
# config/train.yaml for `rosrun badgr_learning train --data DATASET --out RUN --config THIS_FILE`.
# Dataset: config/collect_plan_sim.yaml (56 sim worlds, 5 min each: urban seeds 1-40 with the LIDAR
# detector, offroad seeds 1-6 and offroad_dense seeds 1-8, 11, 12 with the IMU detector), exported with
# bumpy_threshold_radps 0.12 (see src/badgr_planner/models/default/README.md).
threads: 1                   # one torch thread: on the shared 2-core VM two threads ran at 56 windows/s,
                             # one at 120-160 (the experiments ran on the other core)
steps: 10000                 # optimiser steps (about 7 epochs of the training windows)
eval_every: 1000             # holdout evaluation (all holdout windows)
checkpoint_every: 1000       # checkpoints/last.pt, so a run can be resumed (--resume)
l2_kernel: 0.0               # no L2: with 1e-2 (the original code's) and Adam, the action path (act1/act2)
                             # decayed to constant features and the model ignored the actions (measured:
                             # predicted y identical for angular -1 and +1 rad/s after 7000 steps)
loss_weights:                # position x5 (the released code: 1): 0.5 * squared error in metres is ~0.01
  collision: 2.0             # per step while the event losses are ~0.3, so with weight 1 the position head
  bumpy: 1.0                 # underfit (1 rad/s arcs predicted 20-30 % short of the true lateral offset)
  position: 5.0
keep_best: true              # export the weights of the lowest holdout loss (checkpoints/best.pt)
holdout_bags:                # two whole worlds held out (never trained on): urban seed 6, offroad seed 6;
                             # patterns, so a recollection (other dates in the names) holds out the same
  - 'offroad_s6_*'
  - 'urban_s6_*'
progress: false              # no tqdm bar in the log
