# Candidate models of the #14 work on the urban experiment (experiments/urban.yaml: same world, pairs and seeds);
# their rows are in results/archive/urban and the README. The 64-world model (H 12 with mirror augmentation, the default
# until commit 2d4f5ce) ran as badgr_mirror; the candidates start from it. It is no longer models/default (that
# is more_onset now), so take it from git: git show 2d4f5ce:src/badgr_planner/models/default/model.pt > M64.pt
# (C=$(rospack find badgr_learning)/config, M=M64.pt, BADGR_MIRROR_MODEL=M64.pt):
#   H 16:  rosrun badgr_learning train --data DATASET --out RUN_H16 --init $M --steps 5000 --config $C/default_model.yaml \
#              --config $C/horizon12.yaml --config $C/mirror.yaml --config $C/horizon16.yaml
#   onset: echo -e 'bumpy_threshold_radps: 0.12\nstuck_onset_s: 0.7' > S.yaml
#          rosrun badgr_learning export COLLECT/offroad* --out DATASET_ONSET --settings S.yaml  (urban files as before)
#          rosrun badgr_learning train --data DATASET_ONSET --out RUN_ONSET --init $M --steps 3000 \
#              --config $C/default_model.yaml --config $C/horizon12.yaml --config $C/mirror.yaml
#   edges, edges_onset: see candidates/offroad.yaml
#   BADGR_H16_MODEL=RUN_H16/model.pt BADGR_ONSET_MODEL=RUN_ONSET/model.pt BADGR_EDGES_MODEL=RUN_EDGES/model.pt \
#   BADGR_EDGES_ONSET_MODEL=RUN_EDGES_ONSET/model.pt \
#       rosrun badgr_eval run experiments/candidates/urban.yaml --out DIR --jobs 1 [--methods NAME]
name: urban_candidates
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 101
    pairs:
      - {start: [5.5, 1.1, 2.514], goal: [-11.3, 13.3]}  # 20.8 m; line: concrete 41%, grass 59%; obstacles on it: wall_0, wall_3, bush_1; paved route 27.3 m
      - {start: [-18.5, -2.9, 0.878], goal: [-3.9, 14.7]}  # 22.9 m; line: concrete 28%, grass 72%; obstacles on it: building_3, wall_3; paved route 29.7 m
      - {start: [-15.7, 10.9, -0.74], goal: [0.5, -3.9]}  # 21.9 m; line: concrete 57%, grass 43%; obstacles on it: building_3, bush_5, pole_10; paved route 26.3 m
      - {start: [11.1, -9.7, 2.554], goal: [-14.7, 7.5]}  # 31.0 m; line: concrete 40%, grass 60%; obstacles on it: building_3, bush_5, pole_10; paved route 38.9 m
      - {start: [-10.7, 7.9, -0.45], goal: [12.1, -3.1]}  # 25.3 m; line: concrete 43%, grass 57%; obstacles on it: bush_8, bush_9, pole_7; paved route 31.3 m
methods:
  - {name: badgr_mirror, policy: badgr, rtf: 1, model: $BADGR_MIRROR_MODEL}   # the 64-world model
  - {name: badgr_mirror_no_bumpy, policy: badgr, rtf: 1, model: $BADGR_MIRROR_MODEL, planner: {alpha_bumpy: 0.0}}
  - {name: badgr_onset, policy: badgr, rtf: 1, model: $BADGR_ONSET_MODEL}   # not shipped
  - {name: badgr_edges, policy: badgr, rtf: 1, model: $BADGR_EDGES_MODEL}
  - {name: badgr_edges_onset, policy: badgr, rtf: 1, model: $BADGR_EDGES_ONSET_MODEL}   # 15/15, bumpiness 0.121 +- 0.017 (records lost, not in results/archive/urban)
  - {name: badgr_edges_onset_last, policy: badgr, rtf: 1, model: $BADGR_EDGES_ONSET_LAST_MODEL}   # candidates/offroad.yaml's commands; 15/15, bumpiness 0.120 +- 0.019 (results/archive/urban_recollected)
  - {name: badgr_more_onset, policy: badgr, rtf: 1, model: $BADGR_MORE_ONSET_MODEL}   # shipped since 54282f7 (models/default); 15/15, bumpiness 0.122 +- 0.017 (results/archive/urban_recollected)
  - {name: badgr_more_long, policy: badgr, rtf: 1, model: $BADGR_MORE_LONG_MODEL}   # candidates/offroad.yaml's commands
  - {name: badgr_relabel03, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL}   # candidates/offroad.yaml's commands; 14/15, 1 collision (results/archive/urban_relabel03)
  - {name: badgr_relabel03_const, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_MODEL, planner: {constant_samples: 41}}   # relabel03, 41 of the 4096 samples constant yaw rates (badgr_planner README)
  - {name: badgr_const, policy: badgr, rtf: 1, planner: {constant_samples: 41}}   # the shipped model, 41 constant samples
  - {name: badgr_relabel03_s2_const, policy: badgr, rtf: 1, model: $BADGR_RELABEL03_S2_MODEL, planner: {constant_samples: 41}}   # seed 2, 41 constant samples
