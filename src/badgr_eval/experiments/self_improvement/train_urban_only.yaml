# The initial-domain model of the self-improvement experiment (README.md here): layered on
# badgr_learning's config/default_model.yaml, trained from scratch on the urban worlds of the default
# dataset only (urban seeds 1-40, 33552 labelled steps), holding out urban seed 6 as the default model does.
steps: 5000
holdout_bags:
  - 'urban_s6_*'
