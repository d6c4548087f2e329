# The paper's urban protocol, in place (issue #28 item 1): the urban experiment's 5 x 5 in urban seed 105,
# where the general model's data has 8 h of random walk (badgr_learning config/generate_general_urban.yaml;
# the paper collected its urban hours in the area it tested in), from start/goal pairs the pair generator
# chose, not the random walk. The model: models/general (its recipe), named by BADGR_GENERAL_MODEL until it
# ships; its fisheye camera is read from its model.json.
# Pairs from `rosrun badgr_eval pairs --world urban --seed 105 -n 5` (each: a paved route and a shorter straight
# line across grass, the first 4 m ahead of each start clear).
#   BADGR_GENERAL_MODEL=DATA/general/model/model.pt rosrun badgr_eval run experiments/candidates/urban_inplace.yaml --out DIR
name: urban_inplace
runs: 5
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 105
    pairs:
      - {start: [10.9, 11.3, -1.979], goal: [1.9, -9.5]}  # 22.7 m; line: concrete 28%, grass 72%; obstacles on it: building_1, wall_2, bush_2, pole_8; paved route 27.2 m
      - {start: [-10.1, 2.7, 0.161], goal: [14.5, 6.7]}  # 24.9 m; line: concrete 34%, grass 66%; obstacles on it: building_3, wall_2, bush_7, bush_9; paved route 30.8 m
      - {start: [0.9, -12.5, 1.185], goal: [10.9, 12.1]}  # 26.6 m; line: concrete 34%, grass 66%; obstacles on it: building_1, wall_2, bush_2, pole_8; paved route 31.4 m
      - {start: [-5.5, 14.1, -0.998], goal: [12.3, -13.5]}  # 32.8 m; line: concrete 34%, grass 66%; obstacles on it: building_1, building_3, bush_8, pole_3; paved route 42.0 m
      - {start: [-9.9, -11.1, 1.854], goal: [-17.3, 14.3]}  # 26.5 m; line: concrete 16%, grass 84%; obstacles on it: building_0, wall_3; paved route 33.6 m
methods:
  - {name: badgr, policy: badgr, model: $BADGR_GENERAL_MODEL}
  - {name: badgr_no_bumpy, policy: badgr, model: $BADGR_GENERAL_MODEL, planner: {alpha_bumpy: 0.0}}
  - {name: lidar, policy: lidar}
  - {name: naive, policy: naive}
