# A candidate beside the general model (issue #28 item 4): its seed 0 fine-tuned on its own data plus urban
# data whose random walk holds its turns (config/generate_turns_urban.yaml), against the same fine-tune on its
# own data alone (the control). The general model's bumpy head reads a whole horizon of hard turn on grass as
# smoother than driving straight, where its data hold almost no such horizon (0.02 % of its urban 12-step
# windows, `rosrun badgr_learning labels_vs_turn DATA/general/urban --horizon 12`); this asks whether data
# that do hold them remove the bias (`rosrun badgr_eval probe`'s grass-frame table).
#   rosrun badgr_learning recipe $(rospack find badgr_planner)/models/general/turns.yaml --out DATA/general
# In the general recipe's folder its first three stages are the general recipe's own, skipped as done (a new
# folder makes them: 74 h of sim time). Writes DATA/general/recipe.json: run it after `general_model`.
name: general_turns
stages:
  - {name: urban, kind: generate, plan: $(find badgr_learning)/config/generate_general_urban.yaml}
  - {name: offroad, kind: generate, plan: $(find badgr_learning)/config/generate_general_offroad.yaml}
  - {name: data, kind: merge, data: [urban, offroad]}
  - {name: turns_urban, kind: generate, plan: $(find badgr_learning)/config/generate_turns_urban.yaml}
  - {name: data_turns, kind: merge, data: [data, turns_urban]}
  - name: turns
    kind: train
    data: data_turns
    init: &init $(find badgr_planner)/models/general/run/seeds/seed_0/model_state.pt
    seeds: [0]
    config: &config
      - $(find badgr_learning)/config/default_model.yaml
      - $(find badgr_learning)/config/general_holdout.yaml
      - $(find badgr_learning)/config/horizon12.yaml
      - $(find badgr_learning)/config/mirror.yaml
    overrides: &overrides {steps: 4000, preload_images: false}
  - {name: turns_control, kind: train, data: data, init: *init, seeds: [0], config: *config, overrides: *overrides}
  - {name: model_turns, kind: model, train: turns}
  - {name: model_turns_control, kind: model, train: turns_control}
