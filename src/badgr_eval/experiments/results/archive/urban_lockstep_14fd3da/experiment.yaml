# Urban experiment of the paper (Sec. V-B, Table I): 5 start locations x 5 runs
# (the paper's 5 x 5) for BADGR, BADGR without the bumpiness cost,
# the LIDAR policy and the naive policy. World seed 101 (no training world uses a seed >= 100).
# Pairs from `rosrun badgr_eval pairs --world urban --seed 101 -n 5` (each: a paved route and a shorter
# straight line across grass, the first 4 m ahead of each start clear). Run: rosrun badgr_eval run experiments/urban.yaml --out DIR
name: urban
runs: 5
sim_time_cap_s: 120
lockstep: true                 # the sim waits for the planner every control period (as fast as the machine computes)
latency_s: 0.05                # the planner's command takes effect 0.05 s of sim time after its observation
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 101
    pairs:
      - {start: [5.5, 1.1, 2.514], goal: [-11.3, 13.3]}  # 20.8 m; line: concrete 41%, grass 59%; obstacles on it: wall_0, wall_3, bush_1; paved route 27.3 m
      - {start: [-18.5, -2.9, 0.878], goal: [-3.9, 14.7]}  # 22.9 m; line: concrete 28%, grass 72%; obstacles on it: building_3, wall_3; paved route 29.7 m
      - {start: [-15.7, 10.9, -0.74], goal: [0.5, -3.9]}  # 21.9 m; line: concrete 57%, grass 43%; obstacles on it: building_3, bush_5, pole_10; paved route 26.3 m
      - {start: [11.1, -9.7, 2.554], goal: [-14.7, 7.5]}  # 31.0 m; line: concrete 40%, grass 60%; obstacles on it: building_3, bush_5, pole_10; paved route 38.9 m
      - {start: [-10.7, 7.9, -0.45], goal: [12.1, -3.1]}  # 25.3 m; line: concrete 43%, grass 57%; obstacles on it: bush_8, bush_9, pole_7; paved route 31.3 m
methods:
  - {name: badgr, policy: badgr}
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
