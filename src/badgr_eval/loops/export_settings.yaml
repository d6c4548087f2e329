# Export settings of the loops here: the labels of the shipped default model's dataset (bumpy when the
# detector's 1 s bumpiness exceeds 0.12 rad/s; src/badgr_planner/models/default/README.md).
bumpy_threshold_radps: 0.12
