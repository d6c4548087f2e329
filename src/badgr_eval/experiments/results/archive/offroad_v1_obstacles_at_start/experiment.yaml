# Off-road experiment of the paper (Sec. V-B, Fig. 7): 5 start locations x 3 runs
# (the paper: 5 x 5; `runs: 5` gives that) for BADGR, the LIDAR policy and the naive
# policy; BADGR's time to goal against LIDAR's. World offroad_dense seed 101
# (training worlds: offroad seeds 1-6, offroad_dense seeds 1-2).
# Pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 101 -n 5` (trees, rocks, thick grass and
# tall grass across each straight line). Run: rosrun badgr_eval run experiments/offroad.yaml --out DIR
name: offroad
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 101
    pairs:
      - {start: [-8.5, 8.5, -0.929], goal: [4.5, -8.9]}  # 21.7 m; line: dirt 45%, thick_grass 55%; obstacles on it: tree_9, rock_6; free route 24.9 m
      - {start: [11.1, -3.5, 2.855], goal: [-9.9, 2.7]}  # 21.9 m; line: dirt 34%, grass 8%, thick_grass 57%; obstacles on it: rock_8, rock_17; free route 27.7 m
      - {start: [16.1, 4.5, -2.622], goal: [-7.7, -9.1]}  # 27.4 m; line: dirt 28%, grass 29%, tall_grass 5%, thick_grass 38%; obstacles on it: tree_1, tree_4, tree_33; free route 29.4 m
      - {start: [17.5, -17.1, 2.216], goal: [1.1, 4.7]}  # 27.3 m; line: dirt 26%, grass 16%, tall_grass 7%, thick_grass 51%; obstacles on it: tree_26, rock_9, rock_12; free route 30.4 m
      - {start: [-6.1, 18.5, -1.384], goal: [-2.1, -2.7]}  # 21.6 m; line: dirt 47%, tall_grass 23%, thick_grass 30%; obstacles on it: tree_28, tree_39; free route 24.4 m
methods:
  - {name: badgr, policy: badgr, rtf: 1}          # the learned planner keeps its 4 Hz only at rtf 1 (2 jobs, 2 cores)
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
