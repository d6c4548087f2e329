# A 3 s horizon (H 12 x dt 0.25 s) instead of the released code's 2 s, layered on default_model.yaml:
#   rosrun badgr_learning train --data DATASET --out RUN --init $(rospack find badgr_planner)/models/default/model.pt \
#       --config $(rospack find badgr_learning)/config/default_model.yaml \
#       --config $(rospack find badgr_learning)/config/horizon12.yaml --steps 5000
# The model's weights do not depend on H (the LSTM steps over the actions), so it fine-tunes from the
# H 8 model. The shipped default model (badgr_planner/models/default) is this fine-tune; the planner plans
# over the model's H (planner.yaml `horizon: 0` reads model.json).
horizon: 12
