# The general model (issue #28 items 1-3): one command from nothing,
#   rosrun badgr_learning recipe $(rospack find badgr_planner)/models/general/recipe.yaml --out DATA/general
# 74 h of sim time made by generate on the paper's 170-degree fisheye (54 h labelled, the resets and stops
# dropped): 200 world seeds (200-399) of each of the five world types and 8 h in each of the two in-place
# worlds (urban and offroad_dense seed 105); three training seeds side by side, H 12 with the mirror from
# scratch. The reported worlds (seeds 101-102) and the validation worlds (103-104) are in no plan.
# Resumable: a rerun skips finished stages (and finished worlds, seeds) and resumes the interrupted one.
name: general
stages:
  - {name: urban, kind: generate, plan: $(find badgr_learning)/config/generate_general_urban.yaml}
  - {name: offroad, kind: generate, plan: $(find badgr_learning)/config/generate_general_offroad.yaml}
  - {name: data, kind: merge, data: [urban, offroad]}
  - name: train
    kind: train
    data: data
    seeds: [0, 1, 2]
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/general_holdout.yaml
      - $(find badgr_learning)/config/horizon12.yaml
      - $(find badgr_learning)/config/mirror.yaml
    # the images (96 x 128 x 3 at 4 Hz: ~40 GB uncompressed for 74 h) are read from their files when drawn,
    # not preloaded (three seeds side by side would hold three copies; train refuses what does not fit)
    overrides: {steps: 30000, preload_images: false}
  - {name: model, kind: model, train: train}
  # candidates beside seed 0's model: the three seeds as one (mean probabilities), and with their disagreement
  # as caution (collision = clamp(mean + 1 x std)); judged on the validation worlds (candidates/val_general.yaml)
  - {name: ensemble, kind: ensemble, train: train}
  - {name: ensemble_caution, kind: ensemble, train: train, caution: 1.0}
