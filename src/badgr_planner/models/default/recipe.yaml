# Rebuilds a model of this folder's kind from nothing with one command (README "How to rebuild"):
#   rosrun badgr_learning recipe $(rospack find badgr_planner)/models/default/recipe.yaml --out DATA/rebuild
# The same 84 worlds x 300 s (made by generate, not collect_many), the same training configs and 35000
# optimiser steps as the shipped chain, in three stages on one dataset: H 8 from scratch, H 12, the mirror.
# Resumable: a rerun skips finished stages (and finished worlds, seeds) and resumes the interrupted one.
name: default
stages:
  - {name: urban, kind: generate, plan: $(find badgr_learning)/config/generate_default_urban.yaml}
  - {name: offroad, kind: generate, plan: $(find badgr_learning)/config/generate_default_offroad.yaml}
  - {name: data, kind: merge, data: [urban, offroad]}
  # H 8 from scratch (shipped: 12000 steps on 56 worlds, then 8000 on 64; keep_best of default_model.yaml)
  - name: base
    kind: train
    data: data
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/generated_holdout.yaml
    overrides: {steps: 20000}
  # a 3 s horizon: H 12 fine-tuned from base's exported weights
  - name: h12
    kind: train
    data: data
    init: base
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/generated_holdout.yaml
      - $(find badgr_learning)/config/horizon12.yaml
    overrides: {steps: 5000}
  # mirror augmentation, the last step's weights kept (shipped: 5000 steps on 64 worlds, then 5000 on 84)
  - name: mirror
    kind: train
    data: data
    init: h12
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/generated_holdout.yaml
      - $(find badgr_learning)/config/horizon12.yaml
      - $(find badgr_learning)/config/mirror.yaml
    overrides: {steps: 10000, keep_best: false}
  - {name: model, kind: model, train: mirror}
