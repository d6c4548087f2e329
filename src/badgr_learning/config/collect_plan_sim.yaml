# Collection plan of the sim model (src/badgr_planner/models/default): 56 worlds (urban, offroad and
# offroad_dense), 5 min of sim time each
# (4.7 h in all; raise the durations and rerun to add more: collect_many collects only what is missing).
#   rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_sim.yaml \
#       --data-dir DATA/collect --jobs 2
# Training world seeds are 1-40 (urban), 1-6 (offroad) and 1-8, 11-12 (offroad_dense; 9-10 are the
# improve loop's target, loops/offroad.yaml); the experiments (src/badgr_eval/experiments) use seeds >= 100.
# Urban with the LIDAR collision detector, off-road with the IMU detector (the paper's choices: the LIDAR
# detector would label tall grass as an obstacle).
rtf: 4
runs:
  - {name: urban_s1, world: urban, seed: 1, detector: lidar, duration: 300}
  - {name: offroad_s1, world: offroad, seed: 1, detector: imu, duration: 300}
  - {name: urban_s2, world: urban, seed: 2, detector: lidar, duration: 300}
  - {name: offroad_s2, world: offroad, seed: 2, detector: imu, duration: 300}
  - {name: urban_s3, world: urban, seed: 3, detector: lidar, duration: 300}
  - {name: offroad_s3, world: offroad, seed: 3, detector: imu, duration: 300}
  - {name: urban_s4, world: urban, seed: 4, detector: lidar, duration: 300}
  - {name: offroad_s4, world: offroad, seed: 4, detector: imu, duration: 300}
  - {name: urban_s5, world: urban, seed: 5, detector: lidar, duration: 300}
  - {name: offroad_s5, world: offroad, seed: 5, detector: imu, duration: 300}
  - {name: urban_s6, world: urban, seed: 6, detector: lidar, duration: 300}
  - {name: offroad_s6, world: offroad, seed: 6, detector: imu, duration: 300}
  - {name: offroad_dense_s1, world: offroad_dense, seed: 1, detector: imu, duration: 300}
  - {name: offroad_dense_s2, world: offroad_dense, seed: 2, detector: imu, duration: 300}
  - {name: urban_s7, world: urban, seed: 7, detector: lidar, duration: 300}
  - {name: offroad_dense_s3, world: offroad_dense, seed: 3, detector: imu, duration: 300}
  - {name: urban_s8, world: urban, seed: 8, detector: lidar, duration: 300}
  - {name: offroad_dense_s4, world: offroad_dense, seed: 4, detector: imu, duration: 300}
  - {name: urban_s9, world: urban, seed: 9, detector: lidar, duration: 300}
  - {name: offroad_dense_s5, world: offroad_dense, seed: 5, detector: imu, duration: 300}
  - {name: urban_s10, world: urban, seed: 10, detector: lidar, duration: 300}
  - {name: offroad_dense_s6, world: offroad_dense, seed: 6, detector: imu, duration: 300}
  - {name: urban_s11, world: urban, seed: 11, detector: lidar, duration: 300}
  - {name: offroad_dense_s7, world: offroad_dense, seed: 7, detector: imu, duration: 300}
  - {name: urban_s12, world: urban, seed: 12, detector: lidar, duration: 300}
  - {name: offroad_dense_s8, world: offroad_dense, seed: 8, detector: imu, duration: 300}
  - {name: urban_s13, world: urban, seed: 13, detector: lidar, duration: 300}
  - {name: urban_s14, world: urban, seed: 14, detector: lidar, duration: 300}
  - {name: urban_s15, world: urban, seed: 15, detector: lidar, duration: 300}
  - {name: urban_s16, world: urban, seed: 16, detector: lidar, duration: 300}
  - {name: urban_s17, world: urban, seed: 17, detector: lidar, duration: 300}
  - {name: urban_s18, world: urban, seed: 18, detector: lidar, duration: 300}
  - {name: urban_s19, world: urban, seed: 19, detector: lidar, duration: 300}
  - {name: urban_s20, world: urban, seed: 20, detector: lidar, duration: 300}
  - {name: urban_s21, world: urban, seed: 21, detector: lidar, duration: 300}
  - {name: urban_s22, world: urban, seed: 22, detector: lidar, duration: 300}
  - {name: urban_s23, world: urban, seed: 23, detector: lidar, duration: 300}
  - {name: urban_s24, world: urban, seed: 24, detector: lidar, duration: 300}
  - {name: urban_s25, world: urban, seed: 25, detector: lidar, duration: 300}
  - {name: urban_s26, world: urban, seed: 26, detector: lidar, duration: 300}
  - {name: urban_s27, world: urban, seed: 27, detector: lidar, duration: 300}
  - {name: offroad_dense_s11, world: offroad_dense, seed: 11, detector: imu, duration: 300}
  - {name: urban_s28, world: urban, seed: 28, detector: lidar, duration: 300}
  - {name: urban_s29, world: urban, seed: 29, detector: lidar, duration: 300}
  - {name: urban_s30, world: urban, seed: 30, detector: lidar, duration: 300}
  - {name: offroad_dense_s12, world: offroad_dense, seed: 12, detector: imu, duration: 300}
  - {name: urban_s31, world: urban, seed: 31, detector: lidar, duration: 300}
  - {name: urban_s32, world: urban, seed: 32, detector: lidar, duration: 300}
  - {name: urban_s33, world: urban, seed: 33, detector: lidar, duration: 300}
  - {name: urban_s34, world: urban, seed: 34, detector: lidar, duration: 300}
  - {name: urban_s35, world: urban, seed: 35, detector: lidar, duration: 300}
  - {name: urban_s36, world: urban, seed: 36, detector: lidar, duration: 300}
  - {name: urban_s37, world: urban, seed: 37, detector: lidar, duration: 300}
  - {name: urban_s38, world: urban, seed: 38, detector: lidar, duration: 300}
  - {name: urban_s39, world: urban, seed: 39, detector: lidar, duration: 300}
  - {name: urban_s40, world: urban, seed: 40, detector: lidar, duration: 300}
