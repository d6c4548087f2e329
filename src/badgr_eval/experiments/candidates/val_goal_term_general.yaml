# The goal term for the general model (issue #28 item 4), once it ships into badgr_planner/models/general: the
# paper's linear goal term against the released code's sigmoid (centre 0.4: flat below about 72 degrees) at
# its own scale 100 and at scale 30, each with and without the bumpy cost (alpha_bumpy 0), on val_general's
# four validation worlds (urban and offroad_dense seeds 103 and 104: in no committed plan, never reported),
# 4 pairs x 4 runs = 64 episodes per method, lockstep, the same episodes for every method. The bumpy cost's
# effect is each form against its own "w/o bumpy cost" (the urban in-place target: bumpiness <= 0.75x and
# less grass); the time to goal and the off-road outcomes are what a flatter term costs or buys.
#   rosrun badgr_eval run experiments/candidates/val_goal_term_general.yaml --out DIR --jobs 2
#   rosrun badgr_eval compare DIR DIR --method-a general_s30 --method-b general --out DIR/compare_s30
#   rosrun badgr_eval compare DIR DIR --method-a general_s30 --method-b general_s30_no_bumpy --out DIR/bumpy_s30
name: val_goal_term_general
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
  - {name: general, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt"}
  - {name: general_no_bumpy, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt",
     planner: {alpha_bumpy: 0.0}}
  - {name: general_s30, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt",
     planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 30.0}}
  - {name: general_s30_no_bumpy, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt",
     planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 30.0, alpha_bumpy: 0.0}}
  - {name: general_s100, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt",
     planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 100.0}}
  - {name: general_s100_no_bumpy, policy: badgr, model: "$(find badgr_planner)/models/general/model.pt",
     planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 100.0, alpha_bumpy: 0.0}}
