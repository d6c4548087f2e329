# The terrain-preference test of issue #28 item 4 (doc/experiments.md, "The fix I would make", step 3): badgr_sim's
# paved_v world, a 24 x 14 m bumpy-grass world with a paved V of two 2.5 m wide concrete legs at +-30 deg from the
# start (-8, 0) to the goal (8, 0) by way of the apex (0, 4.62). The paved route along the centre lines is 18.48 m,
# 1.155 x the 16 m straight line (which is on grass for |x| < 5.5 m, 69 % of it); no obstacles. The start faces
# along the first leg (30 deg), so nothing forces the robot off the pavement at t = 0.
# Pair 0 is the issue's test; pair 1 (doc/experiments.md's "harder second test") starts facing the goal.
# It passes when BADGR keeps >= 90 % of its ground-truth path on concrete in >= 9 of the 10 runs and BADGR w/o the
# bumpy cost has >= 30 % on grass in >= 9 of 10: the records' terrain_fraction (records/*.json; the summary's
# terrain_fraction_success is only the mean over the runs that reached the goal). Run, then list the runs:
#   rosrun badgr_eval run experiments/candidates/paved_v.yaml --out DIR --jobs 2
#   python -c 'import glob, json, sys; [print(r["method"], r["run"], r["outcome"], r["terrain_fraction"]) for r in
#       sorted((json.load(open(f)) for f in glob.glob(sys.argv[1] + "/records/*.json")),
#       key=lambda r: (r["method"], r["run"]))]' DIR
# A candidate model: uncomment its method line, BADGR_CANDIDATE_MODEL=RUN/model.pt rosrun badgr_eval run ... --methods
# badgr_candidate,badgr_candidate_no_bumpy. The rostest of the same layout: badgr/test/learned/pending/sim_paved_v_badgr.test.
name: paved_v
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
      - {start: [-8.0, 0.0, 0.0], goal: [8.0, 0.0]}  # the harder one: facing the goal (as pairs.py sets a start), so keeping to the pavement takes a 30 deg turn left
methods:
  - {name: badgr, policy: badgr}   # shipped model, commit cb5b576: 10/10 goal, 0/10 >= 90 % concrete (0.18-0.37): straight across (doc/measurements.md)
  - {name: badgr_no_bumpy, policy: badgr, planner: {alpha_bumpy: 0.0}}   # the same: 10/10 goal, 10/10 >= 30 % grass (0.66-0.83)
  - {name: badgr_sigmoid, policy: badgr, planner: {goal_angle_form: sigmoid}}   # the released code's goal term
  - {name: badgr_sigmoid_no_bumpy, policy: badgr, planner: {goal_angle_form: sigmoid, alpha_bumpy: 0.0}}
  # - {name: badgr_candidate, policy: badgr, model: $BADGR_CANDIDATE_MODEL}
  # - {name: badgr_candidate_no_bumpy, policy: badgr, model: $BADGR_CANDIDATE_MODEL, planner: {alpha_bumpy: 0.0}}
