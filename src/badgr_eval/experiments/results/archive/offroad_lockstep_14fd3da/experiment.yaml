# Off-road experiment of the paper (Sec. V-B, Fig. 7): 5 start locations x 5 runs
# (the paper's 5 x 5) for BADGR, the LIDAR policy and the naive
# policy; BADGR's time to goal against LIDAR's. World offroad_dense seed 101
# (no training world uses a seed >= 100: models/default README).
# Pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 101 -n 5` (trees, rocks, thick grass and
# tall grass across each straight line, the first 4 m ahead of each start clear). Run: rosrun badgr_eval run experiments/offroad.yaml --out DIR
name: offroad
runs: 5
sim_time_cap_s: 120
lockstep: true                 # the sim waits for the planner every control period (as fast as the machine computes)
latency_s: 0.05                # the planner's command takes effect 0.05 s of sim time after its observation
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 101
    pairs:
      - {start: [8.3, -11.1, 2.338], goal: [-13.7, 11.7]}  # 31.7 m; line: dirt 56%, grass 4%, tall_grass 10%, thick_grass 31%; obstacles on it: tree_54, rock_6, rock_8; free route 35.2 m
      - {start: [-15.3, -14.7, 0.569], goal: [11.3, 2.3]}  # 31.6 m; line: dirt 53%, grass 9%, tall_grass 8%, thick_grass 30%; obstacles on it: tree_4, tree_33, tree_36; free route 33.6 m
      - {start: [-7.3, -6.3, 1.445], goal: [-4.7, 14.3]}  # 20.8 m; line: dirt 57%, tall_grass 22%, thick_grass 21%; obstacles on it: tree_24, tree_35, rock_8, rock_17; free route 23.0 m
      - {start: [-15.1, -0.3, -0.199], goal: [18.7, -7.1]}  # 34.5 m; line: dirt 41%, grass 19%, thick_grass 40%; obstacles on it: tree_24, rock_7, rock_14; free route 39.4 m
      - {start: [14.9, 14.3, -2.058], goal: [0.5, -12.9]}  # 30.8 m; line: dirt 43%, grass 24%, tall_grass 13%, thick_grass 19%; obstacles on it: tree_9, tree_51, tree_54; free route 33.3 m
methods:
  - {name: badgr, policy: badgr}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
