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
  - {name: bb, policy: badgr, model: $BB_MODEL}
  - {name: bb_sigmoid, policy: badgr, model: $BB_MODEL, planner: {goal_angle_form: sigmoid}}
  - {name: ctl, policy: badgr, model: $CTL_MODEL}
  - {name: ctl_sigmoid, policy: badgr, model: $CTL_MODEL, planner: {goal_angle_form: sigmoid}}
