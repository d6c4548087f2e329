# The target-only model of the self-improvement experiment (README.md here), layered on badgr_learning's
# config/default_model.yaml and horizon12.yaml: from scratch on the improve loop's target-area data alone,
# as many steps as the initial model; its holdout (the loop's held-out chunks) is written by the script.
steps: 8000
