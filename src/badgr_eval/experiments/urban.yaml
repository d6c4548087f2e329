# Urban experiment of the paper (Sec. V-B, Table I): 5 start locations x 5 runs for BADGR, BADGR without the
# bumpiness cost, the LIDAR policy and the naive policy. World seed 101 (training worlds use seeds 1-6).
# Pairs from `rosrun badgr_eval pairs --world urban --seed 101 -n 5` (each: a paved route and a shorter
# straight line across grass). Run: rosrun badgr_eval run experiments/urban.yaml --out DIR
name: urban
runs: 5
sim_time_cap_s: 150
rtf: 2
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 101
    pairs:
      - {start: [-3.1, -4.7, 0.985], goal: [10.3, 15.5]}  # 24.2 m; line: concrete 39%, grass 61%; obstacles on it: building_4, wall_3, pole_2, pole_4; paved route 31.6 m
      - {start: [-10.1, -3.7, 0.173], goal: [10.5, -0.1]}  # 20.9 m; line: concrete 41%, grass 59%; obstacles on it: wall_2, wall_3, bush_1, pole_4; paved route 24.9 m
      - {start: [18.3, -3.3, 2.804], goal: [-3.9, 4.5]}  # 23.5 m; line: concrete 49%, grass 51%; obstacles on it: building_4, wall_1, bush_1, pole_7; paved route 32.2 m
      - {start: [12.5, -2.7, 2.327], goal: [-4.3, 15.1]}  # 24.5 m; line: concrete 50%, grass 50%; obstacles on it: building_0, building_4, bush_1, pole_7; paved route 30.6 m
      - {start: [-4.7, 16.1, -0.839], goal: [13.1, -3.7]}  # 26.6 m; line: concrete 52%, grass 48%; obstacles on it: building_0, building_4, bush_1, pole_7; paved route 33.0 m
methods:
  - {name: badgr, policy: badgr}
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
