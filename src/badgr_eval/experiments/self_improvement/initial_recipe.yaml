# The self-improvement experiment's initial model (README.md here: the paper's Sec. V-C): the urban worlds
# only, so the off-road target area is new to it. One command from nothing:
#   rosrun badgr_learning recipe $(rospack find badgr_eval)/experiments/self_improvement/initial_recipe.yaml \
#       --out DATA/self_improvement/initial
# 40 urban worlds x 300 s from generate (the default model's urban worlds, rendered with the 170-degree fisheye;
# generate_initial_urban.yaml), then 8000 optimiser steps at H 12 from scratch.
name: self_improvement_initial
stages:
  - {name: urban, kind: generate, plan: generate_initial_urban.yaml}
  - name: train
    kind: train
    data: urban
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/horizon12.yaml
      - train_initial.yaml
  - {name: model, kind: model, train: train}
