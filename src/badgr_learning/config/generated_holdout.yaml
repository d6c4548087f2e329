# Layered on default_model.yaml for data made by generate: the same two held-out worlds, named as generate
# names its files (<world>_s<seed>.h5; collect_many's bags carry a date, hence default_model.yaml's
# patterns urban_s6_*, offroad_s6_*, which match no generated file).
holdout_bags:
  - urban_s6
  - offroad_s6
