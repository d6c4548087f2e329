# The improve loop of the self-improvement experiment (the paper's Sec. V-C; experiments/self_improvement/
# README.md): the initial model (urban worlds only) gathers 3 h 20 min of random walk in the target area,
# offroad_dense seed 9, through generate; it is fine-tuned on its urban data plus the new data (2 of the 20
# chunks held out, so 3 h trains) and judged on target_quick.yaml (5 pairs x 1 run). scripts/self_improvement
# runs it with the initial model and its data:
#   rosrun badgr_eval improve $(rospack find badgr_eval)/loops/self_improvement.yaml \
#       --data DIR/initial/urban --model DIR/models/zero_shot/model.pt --out DIR/improve
name: self_improvement
model: MODEL                      # replaced by --model
data: DATASET_DIR                 # replaced by --data
rounds: 1
collect:
  via: generate
  camera: fisheye                 # the initial model's camera (generate_initial_urban.yaml)
  worlds:
    - {type: offroad_dense, seed: 9, detector: imu}
  sim_time_s: 12000               # 3 h 20 min
  chunk_s: 600                    # 20 chunks, one dataset file each
  jobs: 2
export:
  settings: export_settings_offroad.yaml
train:
  config:                         # the initial model's (its train_initial.yaml's holdout aside)
    - ../../badgr_learning/config/default_model.yaml
    - ../../badgr_learning/config/horizon12.yaml
  overrides: {steps: 4000}
  holdout_fraction: 0.1
evaluate:
  experiment: ../experiments/self_improvement/target_quick.yaml
  methods: [badgr]
  metric: success
