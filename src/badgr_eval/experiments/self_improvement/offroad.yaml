# The self-improvement experiment's evaluation (the paper's Sec. V-C, Fig. 8): three models on the target
# domain, the start/goal pairs and seeds of ../offroad.yaml (world offroad_dense seed 101, never collected
# in): zero-shot (urban data only), target-domain only (off-road data only), the urban model fine-tuned
# on urban + off-road data, and for reference the shipped default model (the badgr row of ../offroad.yaml;
# the committed results ran with that of commit 14d021b: all data, from scratch, 10000 steps). The models are made by scripts/self_improvement, which runs
# this file with SELF_IMPROVEMENT_MODELS set to its models directory:
#   rosrun badgr_eval self_improvement DATASET_DIR            (README.md of this directory)
name: self_improvement_offroad
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 101
    pairs:                        # the pairs of ../offroad.yaml
      - {start: [8.3, -11.1, 2.338], goal: [-13.7, 11.7]}
      - {start: [-15.3, -14.7, 0.569], goal: [11.3, 2.3]}
      - {start: [-7.3, -6.3, 1.445], goal: [-4.7, 14.3]}
      - {start: [-15.1, -0.3, -0.199], goal: [18.7, -7.1]}
      - {start: [14.9, 14.3, -2.058], goal: [0.5, -12.9]}
methods:                          # the learned planner keeps its 4 Hz only at rtf 1 (2 jobs, 2 cores)
  - name: zero_shot
    policy: badgr
    model: "${SELF_IMPROVEMENT_MODELS}/zero_shot/model.pt"
    rtf: 1
  - name: target_only
    policy: badgr
    model: "${SELF_IMPROVEMENT_MODELS}/target_only/model.pt"
    rtf: 1
  - name: finetuned
    policy: badgr
    model: "${SELF_IMPROVEMENT_MODELS}/finetuned/model.pt"
    rtf: 1
  - name: all_data_default
    policy: badgr                 # no model: the shipped default (badgr_planner/models/default)
    rtf: 1
