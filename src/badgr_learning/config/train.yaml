# Training defaults of `rosrun badgr_learning train` (the same values as badgr_learning.train.DEFAULTS;
# test_train.py checks they agree). Override any subset with --config YAML.
seed: 0                      # seeds python, numpy and torch (per DDP rank: seed + rank)
device: auto                 # auto (cuda if present) | cpu | cuda
threads: 1                   # torch intra-op threads per process: 1 = one CPU (on a shared 2-core VM 6x
                             # faster than 2 threads, see README); 0 = torch's default (all cores)
horizon: 8                   # H: actions / predicted steps per window
dt: 0.25                     # seconds per step; must match the dataset's rate [s]
image_height: null           # model input height; must match the dataset [px]; null: the height export
                             # stores (badgr_learning.settings.ExportSettings)
image_width: null            # model input width; must match the dataset [px]; null: export's width
action_low: null             # lower action limits: [linear m/s, angular rad/s]; null: linear_min_mps and
                             # angular_min_radps of the default robot's profile (profile.DEFAULT_ROBOT)
action_high: null            # upper action limits: [linear m/s, angular rad/s]; null: that profile's
                             # linear_max_mps and angular_max_radps
batch_size: 32               # windows per optimiser step and process
lr: 1.0e-4                   # Adam learning rate
steps: 20000                 # optimiser steps (the original code ran 2e5 on a GPU)
loss_weights:                # multipliers of the per-head losses
  collision: 2.0
  bumpy: 1.0
  position: 1.0
bumpy_pos_weight: 0.2        # pos_weight of the bumpy cross-entropy (original code)
l2_kernel: 1.0e-2            # loss += 0.5 * l2_kernel * sum(w^2) over kernels (no biases)
balance_collision: true      # 50/50 windows with / without a collision label
balance_bumpy: false         # true: half the draws train the bumpy head alone, 50/50 all-bumpy windows
                             # against the rest (the original code's bumpy network); the other half
                             # collision and position
mirror_prob: 0.0             # training windows mirrored left <-> right (image flipped, yaw rate and lateral
                             # position negated) with this probability; 0: none, as the original code
bf16_autocast: false         # forward and losses under torch.autocast(bfloat16) on the training device;
                             # weights, gradients, Adam and the holdout evaluation stay fp32. Faster only
                             # where the CPU has AVX512-BF16 / AMX (or on a GPU); false: fp32
holdout_fraction: 0.1        # fraction of bags held out (at least one when there are 2+)
holdout_bags: []             # or named bags (file stems or shell patterns: 'urban_s6_*'); wins over the fraction
eval_every: 1000             # steps between holdout evaluations
eval_max_windows: 4096       # holdout windows evaluated (evenly spaced subset beyond this)
checkpoint_every: 1000       # steps between checkpoints (checkpoints/last.pt)
keep_best: false             # export the weights of the lowest holdout loss (checkpoints/best.pt,
                             # written at every evaluation that improves it); metrics.json: best_step
log_every: 50                # steps between CSV / TensorBoard rows
num_workers: 0               # DataLoader workers per process
preload_images: true         # load all images into memory (false: read from HDF5 per item)
progress: true               # tqdm bar on rank 0
