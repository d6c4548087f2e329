# Validation world for the goal term's form (issue #28 item 4, badgr_planner goal_angle_form): urban seed 104 (in no
# collection plan and no reported experiment), 4 pairs from `rosrun badgr_eval pairs --world urban --seed 104 -n 4`,
# 3 runs each, lockstep. Candidates are chosen here, never on the reported worlds (urban / offroad_dense 101).
#   rosrun badgr_eval run experiments/candidates/val_urban_104.yaml --out DIR --jobs 2
#   rosrun badgr_eval compare DIR DIR --method-a badgr_sigmoid --method-b badgr
name: val_urban_104
runs: 3
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 104
    pairs:
      - {start: [-17.7, -11.3, 0.902], goal: [3.5, 15.5]}  # 34.2 m; line: concrete 37%, grass 63%; obstacles on it: wall_2; paved route 38.6 m
      - {start: [4.9, -15.9, 1.445], goal: [8.7, 14.1]}  # 30.2 m; line: concrete 59%, grass 41%; obstacles on it: wall_0, bush_9, bush_13; paved route 32.1 m
      - {start: [-13.1, 5.9, -0.819], goal: [3.9, -12.3]}  # 24.9 m; line: concrete 59%, grass 41%; obstacles on it: wall_1, bush_12; paved route 31.6 m
      - {start: [-7.9, -3.5, 0.578], goal: [11.1, 8.9]}  # 22.7 m; line: concrete 61%, grass 39%; obstacles on it: wall_0, bush_0, pole_3; paved route 24.8 m
methods:
  - {name: badgr, policy: badgr}
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}
  - {name: badgr_sigmoid, policy: badgr, planner: {goal_angle_form: sigmoid}}
  - {name: badgr_sigmoid_no_bumpy, policy: badgr, planner: {goal_angle_form: sigmoid, alpha_bumpy: 0.0}}
