# Mirror augmentation, layered on default_model.yaml (and horizon12.yaml): half the training windows are
# the robot's mirror image (camera image flipped left <-> right, yaw rates and lateral positions negated;
# dataset.mirror). The released code has no augmentation. Why: the model of 4.0 h of data read obstacles on
# its left and on its right differently (badgr_planner/models/default/README.md, "Left and right").
#   rosrun badgr_learning train --data DATASET --out RUN --init $(rospack find badgr_planner)/models/default/model.pt \
#       --config $(rospack find badgr_learning)/config/default_model.yaml \
#       --config $(rospack find badgr_learning)/config/horizon12.yaml \
#       --config $(rospack find badgr_learning)/config/mirror.yaml --steps 5000
mirror_prob: 0.5
