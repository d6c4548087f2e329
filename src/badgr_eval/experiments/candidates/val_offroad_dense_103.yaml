# A validation world for planner and model variants, not an evaluation world: offroad_dense seed 103 (in no
# collection plan), 4 pairs from `rosrun badgr_eval pairs --world offroad_dense --seed 103 -n 4`, 2 runs each.
# Results in results/archive/val_offroad_dense_103: badgr and badgr_best ran with the model of commit 50963aa (then
# the default), badgr_mirror with the 64-world model (the default until commit 2d4f5ce: BADGR_MIRROR_MODEL, see
# candidates/offroad.yaml); today `badgr` runs the 84-world model, as badgr_more_onset:
#   [BADGR_EDGES_ONSET_MODEL=RUN_EDGES_ONSET/model.pt] rosrun badgr_eval run experiments/candidates/val_offroad_dense_103.yaml --out DIR --jobs 1
name: val_offroad_dense_103
runs: 2
sim_time_cap_s: 120
rtf: 1
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 103
    pairs:
      - {start: [10.1, 12.7, -3.067], goal: [-14.1, 10.9]}
      - {start: [-18.9, -18.9, 0.44], goal: [8.7, -5.9]}
      - {start: [-17.1, 14.5, -1.001], goal: [-0.3, -11.7]}
      - {start: [-1.3, -15.7, 0.812], goal: [17.3, 3.9]}
methods:
  - {name: badgr, policy: badgr}
  - {name: badgr_best, policy: badgr, planner: {use_best_sample: true}}
  - {name: badgr_mirror, policy: badgr, model: $BADGR_MIRROR_MODEL}
  - {name: badgr_edges_onset, policy: badgr, model: $BADGR_EDGES_ONSET_MODEL}   # candidates/offroad.yaml's commands; 3/8, 5 collisions (records lost, not in results/)
  - {name: badgr_edges_onset_last, policy: badgr, model: $BADGR_EDGES_ONSET_LAST_MODEL}   # candidates/offroad.yaml's commands; 1/8, 5 collisions (results/archive/val_offroad_dense_103_recollected)
  - {name: badgr_more_onset, policy: badgr, model: $BADGR_MORE_ONSET_MODEL}   # shipped since 54282f7; 4/8, 4 collisions
  - {name: badgr_more_long, policy: badgr, model: $BADGR_MORE_LONG_MODEL}   # candidates/offroad.yaml's commands; 4/8, 3 collisions, 1 trapped (results/archive/val_offroad_dense_103_more_long)
  - {name: badgr_relabel03, policy: badgr, model: $BADGR_RELABEL03_MODEL}   # candidates/offroad.yaml's commands; 3/8, 5 collisions (results/archive/val_offroad_dense_103_relabel03)
  - {name: badgr_relabel03_s1, policy: badgr, model: $BADGR_RELABEL03_S1_MODEL}   # relabel03's recipe, training seed 1 (SEED1.yaml: 'seed: 1')
  - {name: badgr_relabel03_s2, policy: badgr, model: $BADGR_RELABEL03_S2_MODEL}   # relabel03's recipe, training seed 2
  - {name: badgr_relabel03_apos05, policy: badgr, model: $BADGR_RELABEL03_MODEL, planner: {alpha_pos: 0.5}}   # relabel03, the goal weight halved
  - {name: badgr_relabel03_best, policy: badgr, model: $BADGR_RELABEL03_MODEL, planner: {use_best_sample: true}}   # relabel03, executing the best sample
  - {name: badgr_relabel03_const, policy: badgr, model: $BADGR_RELABEL03_MODEL, planner: {constant_samples: 41}}   # relabel03, 41 of the 4096 samples constant yaw rates (badgr_planner README)
  - {name: badgr_const, policy: badgr, planner: {constant_samples: 41}}   # the shipped model, 41 constant samples
  - {name: badgr_relabel03_s2_const, policy: badgr, model: $BADGR_RELABEL03_S2_MODEL, planner: {constant_samples: 41}}   # seed 2, 41 constant samples
