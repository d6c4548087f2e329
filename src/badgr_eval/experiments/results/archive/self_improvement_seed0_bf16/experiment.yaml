# The self-improvement experiment (the paper's Sec. V-C, Fig. 8; README.md here): three models on 5 x 5
# start/goal pairs in the target area, offroad_dense seed 9, which no model but the two trained on the target
# data has seen (the improve loop's world; in no generate or collection plan):
#   zero_shot    the initial model (initial_recipe.yaml: urban worlds only)
#   target_only  from scratch on the 3 h collected in the target area alone
#   finetuned    the initial model fine-tuned on its urban data plus the 3 h (the improve loop's round 1)
# The models are made by scripts/self_improvement, which runs this file with SELF_IMPROVEMENT_MODELS set to
# its models folder:  rosrun badgr_eval self_improvement --out DIR   (README.md here)
# Pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 9 -n 5` (trees, rocks, tall and thick
# grass across each straight line, the first 4 m ahead of each start clear).
name: self_improvement
runs: 5
sim_time_cap_s: 120
lockstep: true                 # the sim waits for the planner every control period
latency_s: 0.05
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 9
    pairs:
      - {start: [14.7, -14.5, 2.111], goal: [-2.7, 14.5]}  # 33.8 m; line: dirt 30%, grass 14%, tall_grass 29%, thick_grass 27%; obstacles on it: tree_3, tree_12, tree_19, tree_34, rock_6; free route 38.2 m
      - {start: [4.7, 7.5, -1.284], goal: [11.9, -16.9]}  # 25.4 m; line: dirt 32%, grass 18%, tall_grass 36%, thick_grass 14%; obstacles on it: tree_12, tree_15, tree_34, rock_6, rock_17; free route 30.2 m
      - {start: [-11.5, 17.9, -0.794], goal: [10.5, -4.5]}  # 31.4 m; line: dirt 43%, grass 17%, tall_grass 16%, thick_grass 25%; obstacles on it: tree_18, tree_26, tree_68, rock_6, rock_11; free route 36.5 m
      - {start: [4.3, -12.1, 1.245], goal: [14.5, 18.1]}  # 31.9 m; line: dirt 15%, grass 49%, tall_grass 19%, thick_grass 18%; obstacles on it: tree_12, tree_17, tree_60, tree_64; free route 34.8 m
      - {start: [-10.9, 11.1, -0.539], goal: [15.5, -4.7]}  # 30.8 m; line: dirt 35%, grass 0%, tall_grass 41%, thick_grass 24%; obstacles on it: rock_2, rock_11; free route 34.3 m
methods:
  - {name: zero_shot, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/zero_shot/model.pt"}
  - {name: target_only, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/target_only/model.pt"}
  - {name: finetuned, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/finetuned/model.pt"}
