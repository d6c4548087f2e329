# Validation of self-improvement candidates (issue #28 items 3 and 5): pairs 5-9 of `rosrun badgr_eval pairs
# --world offroad_dense --seed 9 -n 10` in the target area, offroad_dense seed 9 (the first five are
# target.yaml's, the reported ones; these five share no start or goal with them), 10 runs each: 50 episodes
# per candidate, lockstep. The target area is one world by the experiment's design (the paper's Sec. V-C:
# the models are judged where the robot collected), so its validation pairs are in that world; candidates
# are chosen here and only the chosen one drives target.yaml.
# Candidates, in a folder DIR/models/<name>/model.pt (SELF_IMPROVEMENT_MODELS=DIR/models):
#   finetuned          the committed fine-tuned model (models/finetuned, training seed 0)
#   target_only        the committed target-only model (models/target_only, training seed 0)
#   finetuned_seed1    the same recipe with training seed 1 (SEED=1 rosrun badgr_eval self_improvement)
#   target_only_seed1  target_only with training seed 1 (the same run)
#   finetuned_seed2, target_only_seed2   training seed 2 (SEED=2)
#   ensemble_k1        both as one model (rosrun badgr_learning ensemble --model A B --caution 1): the
#                      collision probability is the members' mean plus 1 x their standard deviation
#   ensemble_to3       the three target-only models (seeds 0-2) as one model, their mean probabilities
#                      (rosrun badgr_learning ensemble --model A B C --caution 0)
#   ensemble_to3_k1    the same three with caution 1
#   ensemble_ft3       the three fine-tuned models (seeds 0-2) as one model, their mean probabilities
# then, paired on identical episodes:
#   SELF_IMPROVEMENT_MODELS=DIR/models rosrun badgr_eval run validation.yaml --out DIR/val --jobs 2
#   rosrun badgr_eval compare DIR/val DIR/val --method-a ensemble_k1 --method-b finetuned --out DIR/cmp
name: self_improvement_validation
runs: 10
sim_time_cap_s: 120
lockstep: true
latency_s: 0.05
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 9
    pairs:
      - {start: [8.3, -11.9, 1.599], goal: [7.7, 9.5]}  # 21.4 m; line: dirt 24%, grass 28%, tall_grass 18%, thick_grass 30%; obstacles on it: tree_12, tree_34, tree_43; free route 24.1 m
      - {start: [6.3, 16.5, -1.483], goal: [8.9, -13.1]}  # 29.7 m; line: dirt 30%, grass 16%, tall_grass 32%, thick_grass 22%; obstacles on it: tree_12, tree_34, tree_43; free route 32.7 m
      - {start: [-1.7, 3.5, -2.149], goal: [-14.5, -16.1]}  # 23.4 m; line: dirt 57%, grass 18%, tall_grass 0%, thick_grass 24%; obstacles on it: tree_0, tree_37, tree_66; free route 28.0 m
      - {start: [12.7, -5.5, 2.843], goal: [-15.9, 3.3]}  # 29.9 m; line: dirt 56%, grass 12%, tall_grass 14%, thick_grass 19%; obstacles on it: tree_34, rock_13; free route 32.6 m
      - {start: [-4.9, -9.3, 0.572], goal: [15.9, 4.1]}  # 24.7 m; line: dirt 65%, grass 13%, thick_grass 22%; obstacles on it: tree_22, rock_6, rock_12; free route 27.8 m
methods:
  - {name: finetuned, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/finetuned/model.pt"}
  - {name: finetuned_seed1, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/finetuned_seed1/model.pt"}
  - {name: ensemble_k1, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/ensemble_k1/model.pt"}
  - {name: target_only_seed1, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/target_only_seed1/model.pt"}
  - {name: target_only, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/target_only/model.pt"}
  - {name: finetuned_seed2, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/finetuned_seed2/model.pt"}
  - {name: target_only_seed2, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/target_only_seed2/model.pt"}
  - {name: ensemble_to3, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/ensemble_to3/model.pt"}
  - {name: ensemble_to3_k1, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/ensemble_to3_k1/model.pt"}
  - {name: ensemble_ft3, policy: badgr, model: "${SELF_IMPROVEMENT_MODELS}/ensemble_ft3/model.pt"}
