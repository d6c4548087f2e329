# Validation world for the goal term's form (issue #28 item 4, badgr_planner goal_angle_form): off-road seed 104 (in no
# collection plan and no reported experiment), 4 pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 104 -n 4`,
# 3 runs each, lockstep. Candidates are chosen here, never on the reported worlds (urban / offroad_dense 101).
#   rosrun badgr_eval run experiments/candidates/val_offroad_dense_104.yaml --out DIR --jobs 2
#   rosrun badgr_eval compare DIR DIR --method-a badgr_sigmoid --method-b badgr
name: val_offroad_dense_104
runs: 3
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: imu
worlds:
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
