# A 4 s horizon (H 16 x dt 0.25 s), layered on default_model.yaml, horizon12.yaml and mirror.yaml: a candidate,
# not the shipped model (top-level README, off-road results). It fine-tunes from the shipped H 12 model:
#   rosrun badgr_learning train --data DATASET --out RUN --init $(rospack find badgr_planner)/models/default/model.pt \
#       --config $(rospack find badgr_learning)/config/default_model.yaml \
#       --config $(rospack find badgr_learning)/config/horizon12.yaml \
#       --config $(rospack find badgr_learning)/config/mirror.yaml \
#       --config $(rospack find badgr_learning)/config/horizon16.yaml --steps 5000
# Why: a thick-grass stall is labelled stall_time_s (0.7 s) after the robot stops, about 0.2 m inside the
# patch; at 0.8 m/s a 3 s window holds that label only while the patch is <= ~1.4 m ahead, too close to turn
# away. 4 s sees it ~2.2 m ahead. The planner plans over the model's H (planner.yaml `horizon: 0`).
horizon: 16
