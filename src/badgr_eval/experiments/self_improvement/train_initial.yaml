# The initial-domain model of the self-improvement experiment (README.md here), layered on badgr_learning's
# config/default_model.yaml and horizon12.yaml: from scratch on the urban worlds only (generate's urban
# seeds 1-40, fisheye), urban seed 6 held out (its loss picks the kept checkpoint).
steps: 8000
holdout_bags:
  - urban_s6
