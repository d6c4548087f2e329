# The one round that was run (results: ../experiments/results/archive/improve_offroad_round1/): loops/offroad.yaml
# shortened to 2 x 10 min of collection, 2000 fine-tuning steps, 2 collection runs and 2 episodes side by side.
# It ran from the default model of commit 13baf5d (H 8, with default_model.yaml alone), collecting through
# ROS (collect_many at rtf 4, then export: `via: ros` and `rtf: 4` in collect: reproduce that). The loop now
# collects through generate: the round's 2 x 10 min of sim time take about 1.6 CPU
# minutes (under 2 min of wall time at jobs 2 on an idle 2-core VM; README_improve.md).
#   rosrun badgr_eval improve $(rospack find badgr_eval)/loops/offroad_1round.yaml --data DATASET_DIR --out DIR
name: offroad_self_improve_1round
model: ../../badgr_planner/models/default/model.pt
data: DATASET_DIR                 # replaced by --data
rounds: 1
collect:
  worlds:
    - {type: offroad_dense, seed: 9, detector: imu}
    - {type: offroad_dense, seed: 10, detector: imu}
  sim_time_s: 600                 # per world and round
  chunk_s: 300                    # 2 chunks per world: one dataset file each; 1 of the 4 is the holdout
  jobs: 2                         # generate's worlds side by side
  min_free_gb: 10
export:
  settings: export_settings.yaml  # the default model's labels (bumpy_threshold_radps 0.12)
train:
  config:                         # the shipped model's: default_model.yaml, then its 3 s horizon
    - ../../badgr_learning/config/default_model.yaml
    - ../../badgr_learning/config/horizon12.yaml
  overrides: {steps: 2000}
  holdout_fraction: 0.25
evaluate:
  experiment: ../experiments/offroad.yaml
  methods: [badgr]
  metric: success
  jobs: 2
