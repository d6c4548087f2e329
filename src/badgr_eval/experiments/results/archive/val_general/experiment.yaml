# Model selection for the general model (issue #28 item 3; badgr_planner/models/general): its three training
# seeds and their two ensembles (the recipe's `ensemble` and `ensemble_caution` stages) against the shipped
# model, on val_goal_term's four validation worlds (urban and offroad_dense seeds 103 and 104: in no
# committed plan, never reported), 4 pairs x 4 runs = 64 episodes per candidate, lockstep, the same episodes
# (world, pair, run, noise and planner seeds) for every method. Each model's camera comes from its
# model.json (the general model's fisheye, the shipped model's pinhole). BADGR_GENERAL_RUN is the recipe's
# output folder:
#   rosrun badgr_learning recipe $(rospack find badgr_planner)/models/general/recipe.yaml --out DATA/general
#   BADGR_GENERAL_RUN=DATA/general rosrun badgr_eval run experiments/candidates/val_general.yaml --out DIR --jobs 2
#   rosrun badgr_eval rank DIR --reference badgr      # every candidate against it, the declared rule's choice
#   rosrun badgr_eval compare DIR DIR --method-a general_ensemble --method-b badgr --out DIR/compare_ensemble
# The winner is shipped into models/general; the reported tables then run once, for it alone.
name: val_general
runs: 4
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: both
worlds:
  - type: urban
    seed: 103
    pairs:
      - {start: [8.9, -8.7, 2.492], goal: [-16.1, 10.3]}  # 31.4 m; line: concrete 34%, grass 66%; obstacles on it: building_1, wall_2, pole_5; paved route 40.5 m
      - {start: [14.7, -8.5, 2.521], goal: [-11.3, 10.1]}  # 32.0 m; line: concrete 43%, grass 57%; obstacles on it: building_1, wall_1, wall_3, bush_1, bush_9; paved route 41.3 m
      - {start: [-7.1, 11.9, -0.811], goal: [12.1, -8.3]}  # 27.9 m; line: concrete 46%, grass 54%; obstacles on it: wall_1, wall_3, bush_9; paved route 35.2 m
      - {start: [-18.3, -9.7, 0.937], goal: [-3.3, 10.7]}  # 25.3 m; line: concrete 30%, grass 70%; obstacles on it: building_1, bush_7; paved route 47.2 m
  - type: urban
    seed: 104
    pairs:
      - {start: [-17.7, -11.3, 0.902], goal: [3.5, 15.5]}  # 34.2 m; line: concrete 37%, grass 63%; obstacles on it: wall_2; paved route 38.6 m
      - {start: [4.9, -15.9, 1.445], goal: [8.7, 14.1]}  # 30.2 m; line: concrete 59%, grass 41%; obstacles on it: wall_0, bush_9, bush_13; paved route 32.1 m
      - {start: [-13.1, 5.9, -0.819], goal: [3.9, -12.3]}  # 24.9 m; line: concrete 59%, grass 41%; obstacles on it: wall_1, bush_12; paved route 31.6 m
      - {start: [-7.9, -3.5, 0.578], goal: [11.1, 8.9]}  # 22.7 m; line: concrete 61%, grass 39%; obstacles on it: wall_0, bush_0, pole_3; paved route 24.8 m
  - type: offroad_dense
    seed: 103
    pairs:
      - {start: [10.1, 12.7, -3.067], goal: [-14.1, 10.9]}
      - {start: [-18.9, -18.9, 0.44], goal: [8.7, -5.9]}
      - {start: [-17.1, 14.5, -1.001], goal: [-0.3, -11.7]}
      - {start: [-1.3, -15.7, 0.812], goal: [17.3, 3.9]}
  - type: offroad_dense
    seed: 104
    pairs:
      - {start: [16.5, 18.7, -2.537], goal: [-0.3, 7.1]}  # 20.4 m; line: dirt 7%, grass 49%, tall_grass 22%, thick_grass 22%; obstacles on it: tree_21, tree_53, tree_86; free route 21.8 m
      - {start: [10.9, -5.5, 2.587], goal: [-15.9, 11.1]}  # 31.5 m; line: dirt 48%, tall_grass 30%, thick_grass 22%; obstacles on it: tree_30, tree_71, rock_4; free route 38.7 m
      - {start: [-10.9, -2.1, -0.512], goal: [14.7, -16.5]}  # 29.4 m; line: dirt 64%, thick_grass 36%; obstacles on it: tree_41, tree_52, rock_12; free route 32.3 m
      - {start: [-13.7, 4.9, -0.761], goal: [6.9, -14.7]}  # 28.4 m; line: dirt 68%, thick_grass 32%; obstacles on it: tree_80, rock_11, rock_16; free route 30.6 m
methods:
  - {name: badgr, policy: badgr}          # the shipped model (models/default), the reference
  - {name: general_s0, policy: badgr, model: "${BADGR_GENERAL_RUN}/train/seed_0/model.pt"}
  - {name: general_s1, policy: badgr, model: "${BADGR_GENERAL_RUN}/train/seed_1/model.pt"}
  - {name: general_s2, policy: badgr, model: "${BADGR_GENERAL_RUN}/train/seed_2/model.pt"}
  - {name: general_ensemble, policy: badgr, model: "${BADGR_GENERAL_RUN}/ensemble/model.pt"}
  - {name: general_ensemble_caution, policy: badgr, model: "${BADGR_GENERAL_RUN}/ensemble_caution/model.pt"}
