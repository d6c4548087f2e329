# recipe.yaml in miniature, to try the whole chain in about two minutes (a test runs it:
# badgr_eval/test/python/test_default_recipe.py): generate's smoke plan (one urban and one off-road world,
# 60 s each), then the same three training stages and configs for 20 + 10 + 10 steps, and the model.
#   rosrun badgr_learning recipe $(rospack find badgr_planner)/models/default/recipe_smoke.yaml --out DIR
name: default_smoke
stages:
  - {name: data, kind: generate, plan: $(find badgr_learning)/config/generate_smoke.yaml}
  - name: base
    kind: train
    data: data
    config: [$(find badgr_learning)/config/default_model.yaml]
    overrides: &tiny {steps: 20, eval_every: 10, checkpoint_every: 10, holdout_bags: [offroad_s1]}
  - name: h12
    kind: train
    data: data
    init: base
    config: [$(find badgr_learning)/config/default_model.yaml, $(find badgr_learning)/config/horizon12.yaml]
    overrides: {<<: *tiny, steps: 10}
  - name: mirror
    kind: train
    data: data
    init: h12
    config:
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/horizon12.yaml
      - $(find badgr_learning)/config/mirror.yaml
    overrides: {<<: *tiny, steps: 10, keep_best: false}
  - {name: model, kind: model, train: mirror}
