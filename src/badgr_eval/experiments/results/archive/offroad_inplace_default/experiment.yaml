# The paper's off-road protocol, in place (issue #28 item 1): the off-road experiment's 5 x 5 in offroad_dense
# seed 105, where the general model's data has 8 h of random walk (badgr_learning
# config/generate_general_offroad.yaml; the paper: about 8 h in its off-road area), from start/goal pairs the
# pair generator chose. The model: models/general (its recipe), named by BADGR_GENERAL_MODEL until it ships;
# its fisheye camera is read from its model.json. Targets: BADGR >= 23/25 with LIDAR trapped, faster than
# LIDAR where both arrive.
# Pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 105 -n 5` (trees, rocks, thick and tall grass
# across each straight line, the first 4 m ahead of each start clear).
#   BADGR_GENERAL_MODEL=DATA/general/model/model.pt rosrun badgr_eval run experiments/candidates/offroad_inplace.yaml --out DIR
name: offroad_inplace
runs: 5
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 105
    pairs:
      - {start: [15.9, 6.5, -1.897], goal: [7.5, -18.3]}  # 26.2 m; line: dirt 35%, grass 7%, tall_grass 37%, thick_grass 21%; obstacles on it: tree_43, rock_1; free route 28.3 m
      - {start: [-1.5, -18.5, 0.851], goal: [15.5, 0.9]}  # 25.8 m; line: dirt 23%, grass 8%, tall_grass 60%, thick_grass 9%; obstacles on it: rock_1, rock_17; free route 28.4 m
      - {start: [-12.1, 10.7, -0.481], goal: [11.3, -1.5]}  # 26.4 m; line: dirt 44%, grass 20%, thick_grass 36%; obstacles on it: tree_16, tree_21, rock_16, rock_18; free route 29.1 m
      - {start: [-10.7, 6.7, -0.5], goal: [17.1, -8.5]}  # 31.7 m; line: dirt 38%, grass 14%, tall_grass 22%, thick_grass 26%; obstacles on it: tree_1, tree_48, rock_1; free route 34.1 m
      - {start: [16.5, -9.9, 2.239], goal: [-0.7, 11.9]}  # 27.8 m; line: dirt 55%, tall_grass 18%, thick_grass 27%; obstacles on it: tree_58, rock_4, rock_18; free route 31.7 m
methods:
  - {name: badgr, policy: badgr, model: $BADGR_GENERAL_MODEL}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
