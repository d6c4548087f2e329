# Candidate models of the #14 work on the offroad experiment (experiments/offroad.yaml: same world, pairs and seeds);
# their rows are in results/archive/offroad and the README. The 64-world model (H 12 with mirror augmentation, the default
# until commit 2d4f5ce) ran as badgr_mirror; the candidates start from it. It is no longer models/default (that
# is more_onset now), so take it from git: git show 2d4f5ce:src/badgr_planner/models/default/model.pt > M64.pt
# (C=$(rospack find badgr_learning)/config, M=M64.pt, BADGR_MIRROR_MODEL=M64.pt):
#   H 16:  rosrun badgr_learning train --data DATASET --out RUN_H16 --init $M --steps 5000 --config $C/default_model.yaml \
#              --config $C/horizon12.yaml --config $C/mirror.yaml --config $C/horizon16.yaml
#   onset: echo -e 'bumpy_threshold_radps: 0.12\nstuck_onset_s: 0.7' > S.yaml
#          rosrun badgr_learning export COLLECT/offroad* --out DATASET_ONSET --settings S.yaml  (urban files as before)
#          rosrun badgr_learning train --data DATASET_ONSET --out RUN_ONSET --init $M --steps 3000 \
#              --config $C/default_model.yaml --config $C/horizon12.yaml --config $C/mirror.yaml
#   edges: 10 more off-road worlds (rocks and trees beside tall and thick grass), exported with the settings of
#          DATASET (edges) or DATASET_ONSET (edges_onset) into a copy of it, the same fine-tune for 5000 steps:
#          rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_offroad_edges.yaml \
#              --data-dir COLLECT --jobs 1
#          rosrun badgr_learning export COLLECT/offroad_thick_s9 COLLECT/offroad_thick_s1[0-3] COLLECT/offroad_dense_s1[3-7] \
#              --out DATASET_EDGES --settings SETTINGS    (DATASET_EDGES: DATASET's files plus these)
#          rosrun badgr_learning train --data DATASET_EDGES --out RUN_EDGES --init $M --steps 5000 \
#              --config $C/default_model.yaml --config $C/horizon12.yaml --config $C/mirror.yaml
#   BADGR_H16_MODEL=RUN_H16/model.pt BADGR_ONSET_MODEL=RUN_ONSET/model.pt BADGR_EDGES_MODEL=RUN_EDGES/model.pt \
#   BADGR_EDGES_ONSET_MODEL=RUN_EDGES_ONSET/model.pt \
#       rosrun badgr_eval run experiments/candidates/offroad.yaml --out DIR --jobs 1 [--methods NAME]
# edges_onset's last checkpoint (step 5000; the row is its best holdout step, 3000) reached the goal in 6 of its
# first 14 episodes when the machine holding the data and records was lost; no row.
#   edges_onset_last: all of the above collected again (collect_plan_sim, _thick, _offroad_edges), exported with the
#          onset settings for every off-road world, the same 5000-step fine-tune, keeping the last step:
#          echo 'keep_best: false' > LAST.yaml
#          rosrun badgr_learning train --data DATASET_ONSET --out RUN_LAST --init $M --steps 5000 --config $C/default_model.yaml \
#              --config $C/horizon12.yaml --config $C/mirror.yaml --config LAST.yaml
#   more_onset_last: that dataset plus 10 more off-road worlds (collect_plan_offroad_more.yaml, onset settings), the same
#          fine-tune into RUN_MORE
#   BADGR_EDGES_ONSET_LAST_MODEL=RUN_LAST/model.pt BADGR_MORE_ONSET_MODEL=RUN_MORE/model.pt rosrun badgr_eval run ... --methods NAME
#   more_long: RUN_MORE trained on from its step 5000 to 20000 (a copy of the run dir, same configs):
#          cp -a RUN_MORE RUN_LONG; rosrun badgr_learning train --data DATASET_MORE --out RUN_LONG --resume --steps 20000 \
#              --config $C/default_model.yaml --config $C/horizon12.yaml --config $C/mirror.yaml --config LAST.yaml
#          BADGR_MORE_LONG_MODEL=RUN_LONG/model.pt rosrun badgr_eval run ... --methods badgr_more_long
#   relabel03: every off-road bag of DATASET_MORE relabelled by the IMU detector with impact_speed_drop_mps 0.3
#          (sideswipes the 0.5 m/s default misses; doc/experiments.md), exported with the onset settings beside
#          DATASET_MORE's urban files, the more_onset_last fine-tune from $M:
#          printf 'imu_collision_detector:\n  impact_speed_drop_mps: 0.3\n' > I03.yaml
#          rosrun badgr_drivers relabel bag:=COLLECT/W/B.bag out:=RELABEL/W/B.bag detector:=imu override:=I03.yaml rate:=10
#              (every off-road bag B of every world W)
#          rosrun badgr_learning export RELABEL/* --out DATASET_RELABEL --settings ONSET.yaml  (+ DATASET_MORE's urban files)
#          rosrun badgr_learning train --data DATASET_RELABEL --out RUN_RELABEL --init $M --steps 5000 \
#              --config $C/default_model.yaml --config $C/horizon12.yaml --config $C/mirror.yaml --config LAST.yaml
name: offroad_candidates
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: imu
worlds:
  - type: offroad_dense
    seed: 101
    pairs:
      - {start: [8.3, -11.1, 2.338], goal: [-13.7, 11.7]}  # 31.7 m; line: dirt 56%, grass 4%, tall_grass 10%, thick_grass 31%; obstacles on it: tree_54, rock_6, rock_8; free route 35.2 m
      - {start: [-15.3, -14.7, 0.569], goal: [11.3, 2.3]}  # 31.6 m; line: dirt 53%, grass 9%, tall_grass 8%, thick_grass 30%; obstacles on it: tree_4, tree_33, tree_36; free route 33.6 m
      - {start: [-7.3, -6.3, 1.445], goal: [-4.7, 14.3]}  # 20.8 m; line: dirt 57%, tall_grass 22%, thick_grass 21%; obstacles on it: tree_24, tree_35, rock_8, rock_17; free route 23.0 m
      - {start: [-15.1, -0.3, -0.199], goal: [18.7, -7.1]}  # 34.5 m; line: dirt 41%, grass 19%, thick_grass 40%; obstacles on it: tree_24, rock_7, rock_14; free route 39.4 m
      - {start: [14.9, 14.3, -2.058], goal: [0.5, -12.9]}  # 30.8 m; line: dirt 43%, grass 24%, tall_grass 13%, thick_grass 19%; obstacles on it: tree_9, tree_51, tree_54; free route 33.3 m
methods:
  - {name: badgr_mirror, policy: badgr, rtf: 1, model: $BADGR_MIRROR_MODEL}   # the 64-world model
  - {name: badgr_mirror_h16, policy: badgr, rtf: 1, model: $BADGR_H16_MODEL}   # not shipped
  - {name: badgr_onset, policy: badgr, rtf: 1, model: $BADGR_ONSET_MODEL}   # not shipped
  - {name: badgr_edges, policy: badgr, rtf: 1, model: $BADGR_EDGES_MODEL}
  - {name: badgr_edges_onset, policy: badgr, rtf: 1, model: $BADGR_EDGES_ONSET_MODEL}
  - {name: badgr_edges_onset_last, policy: badgr, rtf: 1, model: $BADGR_EDGES_ONSET_LAST_MODEL}   # 6/15, 5 collisions, 4 trapped (results/archive/offroad_recollected)
  - {name: badgr_more_onset, policy: badgr, rtf: 1, model: $BADGR_MORE_ONSET_MODEL}   # shipped since 54282f7 (models/default); 4/15, 7 collisions, 4 trapped (results/archive/offroad_recollected)
  - {name: badgr_more_long, policy: badgr, rtf: 1, model: $BADGR_MORE_LONG_MODEL}   # more_onset_last trained on to 20000 steps; 3/15, 9 collisions, 3 trapped (results/archive/offroad_more_long)
  - {name: badgr_relabel03, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL}   # off-road bags relabelled with impact_speed_drop_mps 0.3; 10/15, 2 collisions, 3 trapped (results/archive/offroad_relabel03)
  - {name: badgr_relabel03_s1, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_S1_MODEL}   # relabel03's recipe, training seed 1 (SEED1.yaml: 'seed: 1'); fails the tree model check; 8/15, 3 collisions, 4 trapped (results/archive/offroad_relabel03_s1)
  - {name: badgr_relabel03_s2, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_S2_MODEL}   # relabel03's recipe, training seed 2; 4/15, 11 trapped (results/archive/offroad_relabel03_s2)
  - {name: badgr_relabel03_apos05, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL, planner: {alpha_pos: 0.5}}   # relabel03, the goal weight halved; 8/15, 4 collisions, 3 trapped (results/archive/offroad_relabel03_apos05)
  - {name: badgr_relabel03_best, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL, planner: {use_best_sample: true}}   # relabel03, executing the best sample; 8/15, 5 collisions, 2 trapped (results/archive/offroad_relabel03_best)
  - {name: badgr_relabel03_const, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL, planner: {constant_samples: 41}}   # relabel03, 41 of the 4096 samples constant yaw rates (badgr_planner README); 11/15, 3 collisions, 1 trapped (results/archive/offroad_constant_samples)
  - {name: badgr_const, policy: badgr, rtf: 1, planner: {constant_samples: 41}}   # the shipped model, 41 constant samples; 6/15, 1 collision, 8 trapped (results/archive/offroad_constant_samples)
  - {name: badgr_relabel03_s2_const, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_S2_MODEL, planner: {constant_samples: 41}}   # seed 2, 41 constant samples
