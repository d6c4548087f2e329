# Generalisation (issue: "BADGR improves itself", part 3; the paper's Sec. V-D): the shipped default model on
# world seeds no collection used (urban 102, offroad_dense 102) and on a world type no collection used
# (offroad_forest, a forest of 130-179 trees; badgr_sim README), against the LIDAR and naive policies.
# The training worlds and seeds are listed in badgr_planner/models/default/README.md.
# `badgr` runs models/default, the 84-world model since commit 54282f7; results/archive/generalisation was
# measured before it (its badgr row: the model of commit 50963aa; badgr_mirror: the 64-world model);
# results/generalisation with it (`--methods badgr`; its LIDAR and naive rows are the archive's).
# Pairs from `rosrun badgr_eval pairs --world W --seed S -n 3` (obstacles or tall/thick grass across each
# straight line, the first 4 m ahead of each start clear). 3 pairs x 2 runs per world and method.
#   rosrun badgr_eval run $(rospack find badgr_eval)/experiments/generalisation.yaml --out DIR --bags
name: generalisation
runs: 2
sim_time_cap_s: 120
lockstep: true                 # the sim waits for the planner every control period (as fast as the machine computes)
latency_s: 0.05                # the planner's command takes effect 0.05 s of sim time after its observation
detectors: true
detector: both
worlds:
  - type: offroad_forest
    seed: 101
    pairs:
      - {start: [-11.7, 12.5, -0.908], goal: [3.9, -7.5]}  # 25.4 m; line: dirt 41%, grass 29%, tall_grass 17%, thick_grass 13%; obstacles on it: tree_34, tree_138, tree_146; free route 26.9 m
      - {start: [-14.1, -0.3, -0.309], goal: [14.1, -9.3]}  # 29.6 m; line: dirt 58%, grass 16%, tall_grass 13%, thick_grass 14%; obstacles on it: tree_38, tree_48, tree_88, tree_123; free route 31.9 m
      - {start: [18.7, -9.9, 2.868], goal: [-14.1, -0.7]}  # 34.1 m; line: dirt 44%, grass 34%, tall_grass 11%, thick_grass 12%; obstacles on it: tree_38, tree_123; free route 36.6 m
  - type: urban
    seed: 102
    pairs:
      - {start: [9.7, 9.3, -2.026], goal: [-0.1, -10.7]}  # 22.3 m; line: concrete 30%, grass 70%; obstacles on it: wall_4, bush_9; paved route 29.2 m
      - {start: [-2.3, -5.9, 1.007], goal: [10.1, 13.7]}  # 23.2 m; line: concrete 59%, grass 41%; obstacles on it: wall_0, wall_6, bush_11; paved route 28.6 m
      - {start: [-9.5, 3.7, -1.213], goal: [-2.1, -16.1]}  # 21.1 m; line: concrete 18%, grass 82%; obstacles on it: bush_3, bush_8; paved route 24.9 m
  - type: offroad_dense
    seed: 102
    pairs:
      - {start: [1.7, 11.9, -2.126], goal: [-16.3, -17.1]}  # 34.1 m; line: dirt 22%, grass 7%, tall_grass 56%, thick_grass 15%; obstacles on it: tree_2, tree_42, rock_9; free route 38.4 m
      - {start: [13.5, 12.5, -2.481], goal: [-13.5, -8.5]}  # 34.2 m; line: dirt 33%, tall_grass 67%; obstacles on it: tree_47; free route 35.7 m
      - {start: [11.9, 0.7, 2.6], goal: [-12.7, 15.5]}  # 28.7 m; line: dirt 52%, grass 6%, tall_grass 32%, thick_grass 10%; obstacles on it: tree_4, tree_47, tree_61, tree_65; free route 30.9 m
methods:
  - {name: badgr, policy: badgr}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
