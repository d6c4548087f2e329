# Holdout worlds of the general model (models/general/recipe.yaml): the last two seeds of every world type of
# generate_general_*.yaml (10 of 1002 worlds); their loss picks the kept checkpoint (keep_best).
holdout_bags:
  - urban_s398
  - urban_s399
  - offroad_s398
  - offroad_s399
  - offroad_dense_s398
  - offroad_dense_s399
  - offroad_thick_s398
  - offroad_thick_s399
  - offroad_forest_s398
  - offroad_forest_s399
