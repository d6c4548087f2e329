# An improve loop (rosrun badgr_eval improve; schema: the badgr_eval README): the shipped default model
# gathers data in two off-road worlds it was never trained on (offroad_dense seeds 9 and 10; the model saw
# offroad_dense seeds 1-8), fine-tunes on its training data plus the new data, and is judged on the off-road
# experiment (offroad_dense seed 101). Give the starting dataset (the export of the default model's
# collection, badgr_learning config/collect_plan_sim.yaml) on the command line:
#   rosrun badgr_eval improve $(rospack find badgr_eval)/loops/offroad.yaml --data DATASET_DIR --out DIR
# The data is collected through generate (the simulator in-process, labelled as it goes, no bags): one round
# is 2 x 20 min of sim time (about 3 CPU minutes: ~3 min of wall time at jobs 1 on an idle 2-core VM, ~8 min
# at a load of 7; README_improve.md, ~70 MB per world), 3000 training steps (about 25 min at 2-4 steps/s,
# one thread), 15 episodes of the learned planner (about 12 min at rtf 1). On a real robot the collection is
# collect.launch (README_improve.md); `via: ros` runs collect_many + export in the sim instead (about 10 min
# of wall time at rtf 4 on 2 cores).
name: offroad_self_improve
model: ../../badgr_planner/models/default/model.pt
data: DATASET_DIR                 # replaced by --data
rounds: 2
collect:
  via: generate                   # the default; ros: collect_many's bags, then export (add rtf: 4)
  camera: pinhole                 # the default model's camera
  worlds:
    - {type: offroad_dense, seed: 9, detector: imu}
    - {type: offroad_dense, seed: 10, detector: imu}
  sim_time_s: 1200                # per world and round
  chunk_s: 300                    # 4 chunks per world: one dataset file each; 2 of the 8 are the holdout
  jobs: 1
  min_free_gb: 10
export:
  settings: export_settings.yaml  # the default model's labels (bumpy_threshold_radps 0.12)
train:
  config:                         # the shipped model's: default_model.yaml, then its 3 s horizon
    - ../../badgr_learning/config/default_model.yaml
    - ../../badgr_learning/config/horizon12.yaml
  overrides: {steps: 3000}
  holdout_fraction: 0.25
evaluate:
  experiment: ../experiments/offroad.yaml
  methods: [badgr]
  metric: success
