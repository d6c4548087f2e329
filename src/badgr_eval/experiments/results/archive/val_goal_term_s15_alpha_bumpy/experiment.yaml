# Validation of the goal term's form (issue #28 item 4; badgr_planner goal_angle_form, goal_sigmoid_center,
# goal_sigmoid_scale) on four validation worlds, none collected in or reported (urban and offroad_dense seeds
# 103 and 104; 4 pairs each from `rosrun badgr_eval pairs --world W --seed S -n 4`), 4 runs per pair:
# 64 episodes per candidate, lockstep, the shipped model. Candidates are chosen here, never on the reported
# worlds (seeds 101-102); compare each against badgr (linear, the default) on identical episodes:
#   rosrun badgr_eval run experiments/candidates/val_goal_term.yaml --out DIR --jobs 2
#   rosrun badgr_eval compare DIR DIR --method-a badgr_sigmoid_s10 --method-b badgr --out DIR/compare_s10
# sigmoid: f(a) = sigmoid(scale (a / pi - center)). badgr_sigmoid is the released code's (center 0.4, scale
# 100: nothing below 72 degrees, a step there); badgr_sigmoid_s10 (scale 10) keeps a pull towards the goal
# at every angle, less than half the linear one's below 30 degrees (0.018 at 0, 0.089 at 30, 0.18 at 45, 0.5
# at 72, 0.73 at 90 degrees; linear: angle / 180 degrees), so a paved leg 30 degrees off the goal costs 0.07
# more per step than the straight line instead of 0.17. badgr_sigmoid_s15 (scale 15: 0.0025 at 0, 0.029 at
# 30, 0.095 at 45, 0.27 at 60, 0.5 at 72, 0.82 at 90 degrees) puts the paved leg's extra cost at 30 degrees
# (0.027 per step) at the size of the bumpy term, and keeps a small pull at every angle; with its
# badgr_sigmoid_s15_no_bumpy (alpha_bumpy 0) for the issue's ratio of bumpiness with and without the cost.
# badgr_bumpy3 keeps the linear goal term and triples the bumpy term's weight (alpha_bumpy 3: the weighting,
# not the form), badgr_bumpy2 doubles it, with badgr_no_bumpy (linear, alpha_bumpy 0) for the same ratio.
name: val_goal_term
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
  - {name: badgr, policy: badgr}
  - {name: badgr_sigmoid, policy: badgr, planner: {goal_angle_form: sigmoid}}
  - {name: badgr_sigmoid_s10, policy: badgr, planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 10.0}}
  - {name: badgr_sigmoid_s15, policy: badgr, planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 15.0}}
  - {name: badgr_sigmoid_s15_no_bumpy, policy: badgr, planner: {goal_angle_form: sigmoid, goal_sigmoid_scale: 15.0, alpha_bumpy: 0.0}}
  - {name: badgr_bumpy3, policy: badgr, planner: {alpha_bumpy: 3.0}}
  - {name: badgr_bumpy2, policy: badgr, planner: {alpha_bumpy: 2.0}}
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}
