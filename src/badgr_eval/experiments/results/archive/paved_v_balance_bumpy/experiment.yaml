# The balance_bumpy candidate and its control on paved_v pair 0 (doc/experiments.md, "Terrain preference: the two
# fixes, measured"). Both fine-tuned 5000 steps from the shipped model on the default recipe's data (C: badgr_learning/config):
#   rosrun badgr_learning train --data DATA/rebuild/data --out RUN --init $(rospack find badgr_planner)/models/default/model_state.pt \
#       --steps 5000 --config C/default_model.yaml --config C/generated_holdout.yaml --config C/horizon12.yaml \
#       --config C/mirror.yaml --config X.yaml
#   X.yaml: 'balance_bumpy: true' and 'keep_best: false' (candidate) or 'keep_best: false' alone (control)
name: paved_v_candidates28
runs: 10
sim_time_cap_s: 60             # the paved route takes ~20 s at the planner's 0.75-1.25 m/s
lockstep: true                 # the sim waits for the planner every control period (as fast as the machine computes)
latency_s: 0.05                # the planner's command takes effect 0.05 s of sim time after its observation
detectors: true
detector: lidar
worlds:
  - type: paved_v
    seed: 0
    pairs:
      - {start: [-8.0, 0.0, 0.5236], goal: [8.0, 0.0]}  # 16.0 m; line: concrete 31%, grass 69%; no obstacles; paved route 18.5 m
methods:
  - {name: badgr_sigmoid, policy: badgr, planner: {goal_angle_form: sigmoid}}
  - {name: bb, policy: badgr, model: $BADGR_BALANCE_BUMPY_MODEL}
  - {name: bb_sigmoid, policy: badgr, model: $BADGR_BALANCE_BUMPY_MODEL, planner: {goal_angle_form: sigmoid}}
  - {name: ctl, policy: badgr, model: $BADGR_BALANCE_CONTROL_MODEL}
  - {name: ctl_sigmoid, policy: badgr, model: $BADGR_BALANCE_CONTROL_MODEL, planner: {goal_angle_form: sigmoid}}
