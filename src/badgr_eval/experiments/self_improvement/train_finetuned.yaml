# The fine-tuned model of the self-improvement experiment (README.md here): the urban-only model
# (train_urban_only.yaml) fine-tuned on the whole default dataset (urban + off-road), layered on
# badgr_learning's config/default_model.yaml (same two holdout worlds, urban seed 6 and offroad seed 6).
steps: 3000
