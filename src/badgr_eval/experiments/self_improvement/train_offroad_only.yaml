# The target-domain-only model of the self-improvement experiment (README.md here): layered on
# badgr_learning's config/default_model.yaml, trained from scratch on the off-road worlds of the default
# dataset only (offroad seeds 1-6, offroad_dense seeds 1-8, 11, 12: 16818 labelled steps), holding out
# offroad seed 6 as the default model does.
steps: 5000
holdout_bags:
  - 'offroad_s6_*'
