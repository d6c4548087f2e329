# Urban experiment of the paper (Sec. V-B, Table I): 5 start locations x 3 runs
# (the paper: 5 x 5; `runs: 5` gives that) for BADGR, BADGR without the bumpiness cost,
# the LIDAR policy and the naive policy. World seed 101 (training worlds use seeds 1-6).
# Pairs from `rosrun badgr_eval pairs --world urban --seed 101 -n 5` (each: a paved route and a shorter
# straight line across grass). Run: rosrun badgr_eval run experiments/urban.yaml --out DIR
name: urban
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 101
    pairs:
      - {start: [-2.1, 8.5, -1.101], goal: [10.3, -15.9]}  # 27.4 m; line: concrete 28%, grass 72%; obstacles on it: wall_0, bush_0, bush_8; paved route 35.9 m
      - {start: [13.1, -15.1, 2.689], goal: [-8.3, -4.7]}  # 23.8 m; line: concrete 40%, grass 60%; obstacles on it: wall_4, bush_0; paved route 29.7 m
      - {start: [5.5, 1.1, 2.514], goal: [-11.3, 13.3]}  # 20.8 m; line: concrete 41%, grass 59%; obstacles on it: wall_0, wall_3, bush_1; paved route 27.3 m
      - {start: [-18.5, -2.9, 0.878], goal: [-3.9, 14.7]}  # 22.9 m; line: concrete 28%, grass 72%; obstacles on it: building_3, wall_3; paved route 29.7 m
      - {start: [13.9, -11.1, 2.285], goal: [-3.1, 8.5]}  # 25.9 m; line: concrete 53%, grass 47%; obstacles on it: wall_0, pole_5, pole_6, pole_9; paved route 32.5 m
methods:
  - {name: badgr, policy: badgr, rtf: 1}          # the learned planner keeps its 4 Hz only at rtf 1 (2 jobs, 2 cores)
  - {name: badgr_no_bumpy, policy: badgr, rtf: 1, planner: {alpha_bumpy: 0.0}}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
