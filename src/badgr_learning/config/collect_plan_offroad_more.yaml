# More off-road hours where the experiments fail (doc/experiments.md, "Off-road": the runs end in thick grass
# or at the rocks and trees at its edge; "the next lever is more off-road hours there"): 5 more offroad_thick
# worlds and 5 more offroad_dense worlds beyond collect_plan_offroad_edges.yaml, IMU detector, 5 min of sim
# time per world.
#   rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_offroad_more.yaml \
#       --data-dir DATA/collect --jobs 2
# Seeds in no other plan (offroad_dense 9 and 10 belong to the improve loop's example); the experiments use
# seeds >= 100.
rtf: 4
runs:
  - {name: offroad_thick_s14, world: offroad_thick, seed: 14, detector: imu, duration: 300}
  - {name: offroad_dense_s18, world: offroad_dense, seed: 18, detector: imu, duration: 300}
  - {name: offroad_thick_s15, world: offroad_thick, seed: 15, detector: imu, duration: 300}
  - {name: offroad_dense_s19, world: offroad_dense, seed: 19, detector: imu, duration: 300}
  - {name: offroad_thick_s16, world: offroad_thick, seed: 16, detector: imu, duration: 300}
  - {name: offroad_dense_s20, world: offroad_dense, seed: 20, detector: imu, duration: 300}
  - {name: offroad_thick_s17, world: offroad_thick, seed: 17, detector: imu, duration: 300}
  - {name: offroad_dense_s21, world: offroad_dense, seed: 21, detector: imu, duration: 300}
  - {name: offroad_thick_s18, world: offroad_thick, seed: 18, detector: imu, duration: 300}
  - {name: offroad_dense_s22, world: offroad_dense, seed: 22, detector: imu, duration: 300}
