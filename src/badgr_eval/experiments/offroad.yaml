# Off-road experiment of the paper (Sec. V-B, Fig. 7): 5 start locations x 5 runs for BADGR, the LIDAR policy
# and the naive policy; BADGR's time to goal against LIDAR's. World seed 101 (training worlds use seeds 1-6).
# Pairs from `rosrun badgr_eval pairs --world offroad --seed 101 -n 5` (trees, rocks or thick grass across
# each straight line). Run: rosrun badgr_eval run experiments/offroad.yaml --out DIR
name: offroad
runs: 5
sim_time_cap_s: 150
rtf: 2
detectors: true
detector: imu
worlds:
  - type: offroad
    seed: 101
    pairs:
      - {start: [12.5, 0.9, -2.696], goal: [-9.7, -9.7]}  # 24.6 m; line: dirt 40%, grass 24%, tall_grass 1%, thick_grass 36%; obstacles on it: tree_12, rock_4, rock_6; free route 26.8 m
      - {start: [7.3, 4.7, -2.176], goal: [-5.3, -13.5]}  # 22.1 m; line: dirt 41%, grass 25%, thick_grass 35%; obstacles on it: tree_8, tree_19, tree_20; free route 23.8 m
      - {start: [3.5, -12.7, 2.061], goal: [-12.5, 17.3]}  # 34.0 m; line: dirt 70%, thick_grass 30%; obstacles on it: tree_19, rock_3, rock_12; free route 36.6 m
      - {start: [7.7, -11.5, 2.25], goal: [-10.7, 11.3]}  # 29.3 m; line: dirt 69%, grass 8%, thick_grass 23%; obstacles on it: rock_3, rock_9; free route 31.6 m
      - {start: [-15.1, -1.9, 0.068], goal: [11.5, -0.1]}  # 26.7 m; line: dirt 60%, grass 20%, thick_grass 20%; obstacles on it: tree_2, tree_28, rock_6, rock_12; free route 29.2 m
methods:
  - {name: badgr, policy: badgr}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
