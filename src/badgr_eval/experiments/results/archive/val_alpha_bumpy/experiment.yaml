# The bumpy term's weight (issue #28 item 4; badgr_planner alpha_bumpy), on a second set of validation worlds:
# urban and offroad_dense seeds 106 and 107, none collected in or reported (4 pairs each from
# `rosrun badgr_eval pairs --world W --seed S -n 4`), 4 runs per pair: 64 episodes per method, lockstep, the
# linear goal term. val_goal_term.yaml (seeds 103-104) could not rank alpha_bumpy 2 and 3 against 1 on its 64
# episodes (+0.047 each, p 0.6); these are 64 more, and two training seeds of the default recipe: the shipped
# model (badgr*) and the recipe's rebuild, models/recipe_default (recipe_*). badgr_no_bumpy (alpha_bumpy 0)
# asks again whether the bumpy cost is half of BADGR's off-road successes, as on seeds 103-104. Compare each weight against 1 on
# identical episodes, per model, and pooled with the seeds-103-104 records of val_goal_term:
#   rosrun badgr_eval run experiments/candidates/val_alpha_bumpy.yaml --out DIR --jobs 2
#   rosrun badgr_eval compare DIR DIR --method-a badgr_bumpy2 --method-b badgr --out DIR/compare_b2
#   rosrun badgr_eval compare_seeds DIR --a bumpy2=badgr_bumpy2,recipe_bumpy2 --b bumpy1=badgr,recipe
name: val_alpha_bumpy
runs: 4
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: both
worlds:
  - type: urban
    seed: 106
    pairs:
      - {start: [18.5, 0.1, 2.577], goal: [-3.9, 14.3]}  # 26.5 m; line: concrete 2%, grass 98%; obstacles on it: building_0, building_1, building_2; paved route 34.7 m
      - {start: [-4.3, 12.3, -0.551], goal: [15.9, -0.1]}  # 23.7 m; line: concrete 6%, grass 94%; obstacles on it: building_1, building_2, pole_6; paved route 30.1 m
      - {start: [14.1, -0.3, 2.472], goal: [-9.9, 18.7]}  # 30.6 m; line: concrete 24%, grass 76%; obstacles on it: building_0, building_2; paved route 38.2 m
      - {start: [14.3, -11.5, 2.327], goal: [-9.3, 13.5]}  # 34.4 m; line: concrete 58%, grass 42%; obstacles on it: bush_0, bush_7, bush_13; paved route 38.9 m
  - type: urban
    seed: 107
    pairs:
      - {start: [-1.3, 11.7, -0.655], goal: [15.1, -0.9]}  # 20.7 m; line: concrete 21%, grass 79%; obstacles on it: building_2, bush_6, pole_0; paved route 27.6 m
      - {start: [15.3, 16.5, -2.622], goal: [-12.7, 0.5]}  # 32.2 m; line: concrete 35%, grass 65%; obstacles on it: building_1, wall_0, bush_2; paved route 45.2 m
      - {start: [15.5, 7.5, -2.2], goal: [-1.1, -15.3]}  # 28.2 m; line: concrete 36%, grass 64%; obstacles on it: building_0, wall_1, pole_0; paved route 36.2 m
      - {start: [17.7, -1.3, 2.696], goal: [-13.7, 13.7]}  # 34.8 m; line: concrete 36%, grass 64%; obstacles on it: building_2, pole_0; paved route 39.3 m
  - type: offroad_dense
    seed: 106
    pairs:
      - {start: [-17.1, -2.3, 0.508], goal: [7.7, 11.5]}  # 28.4 m; line: dirt 42%, grass 1%, tall_grass 35%, thick_grass 22%; obstacles on it: tree_10, rock_8, rock_13, rock_21; free route 30.7 m
      - {start: [15.7, 9.5, -2.972], goal: [-4.1, 6.1]}  # 20.1 m; line: dirt 41%, tall_grass 16%, thick_grass 42%; obstacles on it: rock_8, rock_13; free route 21.4 m
      - {start: [-2.7, -12.3, 1.462], goal: [-0.3, 9.7]}  # 22.1 m; line: dirt 18%, grass 25%, tall_grass 51%, thick_grass 6%; obstacles on it: tree_24, tree_62, rock_13, rock_23; free route 23.5 m
      - {start: [-8.7, -0.7, -0.225], goal: [12.3, -5.5]}  # 21.5 m; line: dirt 20%, grass 20%, tall_grass 60%; obstacles on it: tree_11, tree_55, rock_23; free route 23.0 m
  - type: offroad_dense
    seed: 107
    pairs:
      - {start: [6.7, 8.7, 2.74], goal: [-13.1, 17.1]}  # 21.5 m; line: dirt 44%, tall_grass 16%, thick_grass 40%; obstacles on it: tree_20, tree_71; free route 28.5 m
      - {start: [-11.3, 3.9, -0.759], goal: [12.1, -18.3]}  # 32.3 m; line: dirt 47%, grass 4%, tall_grass 17%, thick_grass 32%; obstacles on it: tree_41, tree_50, rock_1; free route 39.0 m
      - {start: [18.5, 16.1, -2.871], goal: [-12.5, 7.5]}  # 32.2 m; line: dirt 46%, grass 18%, tall_grass 21%, thick_grass 15%; obstacles on it: tree_5, tree_8, tree_68; free route 34.7 m
      - {start: [-1.1, 9.9, -1.979], goal: [-13.3, -18.3]}  # 30.7 m; line: dirt 53%, tall_grass 43%, thick_grass 4%; obstacles on it: tree_57, rock_6, rock_10; free route 34.7 m
methods:
  - {name: badgr, policy: badgr}
  - {name: badgr_bumpy2, policy: badgr, planner: {alpha_bumpy: 2.0}}
  - {name: badgr_bumpy3, policy: badgr, planner: {alpha_bumpy: 3.0}}
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}
  - {name: recipe, policy: badgr, model: "$(find badgr_planner)/models/recipe_default/model.pt"}
  - {name: recipe_bumpy2, policy: badgr, model: "$(find badgr_planner)/models/recipe_default/model.pt",
     planner: {alpha_bumpy: 2.0}}
