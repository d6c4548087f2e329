# The worlds of the four pinhole plans (collect_plan_sim, _thick, _offroad_edges, _offroad_more) collected again
# with the fisheye camera (camera_model: fisheye, 170 degrees across, the paper's cameras; badgr_sim README):
# the 44 off-road worlds, offroad_dense and offroad_thick alternating, then
# offroad. Same run names, so collect into another data directory:
#   rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_fisheye_offroad.yaml \
#       --data-dir DATA/collect_fisheye --jobs 2
# Why: two thirds of the pinhole model's off-road collisions touch an obstacle outside the pinhole's 106-degree
# view, 9 in 10 within 170 degrees (doc/experiments.md, "Off-road").
rtf: 4
camera_model: fisheye
runs:
  - {name: offroad_dense_s1, world: offroad_dense, seed: 1, detector: imu, duration: 300}
  - {name: offroad_thick_s1, world: offroad_thick, seed: 1, detector: imu, duration: 300}
  - {name: offroad_dense_s2, world: offroad_dense, seed: 2, detector: imu, duration: 300}
  - {name: offroad_thick_s2, world: offroad_thick, seed: 2, detector: imu, duration: 300}
  - {name: offroad_dense_s3, world: offroad_dense, seed: 3, detector: imu, duration: 300}
  - {name: offroad_thick_s3, world: offroad_thick, seed: 3, detector: imu, duration: 300}
  - {name: offroad_dense_s4, world: offroad_dense, seed: 4, detector: imu, duration: 300}
  - {name: offroad_thick_s4, world: offroad_thick, seed: 4, detector: imu, duration: 300}
  - {name: offroad_dense_s5, world: offroad_dense, seed: 5, detector: imu, duration: 300}
  - {name: offroad_thick_s5, world: offroad_thick, seed: 5, detector: imu, duration: 300}
  - {name: offroad_dense_s6, world: offroad_dense, seed: 6, detector: imu, duration: 300}
  - {name: offroad_thick_s6, world: offroad_thick, seed: 6, detector: imu, duration: 300}
  - {name: offroad_dense_s7, world: offroad_dense, seed: 7, detector: imu, duration: 300}
  - {name: offroad_thick_s7, world: offroad_thick, seed: 7, detector: imu, duration: 300}
  - {name: offroad_dense_s8, world: offroad_dense, seed: 8, detector: imu, duration: 300}
  - {name: offroad_thick_s8, world: offroad_thick, seed: 8, detector: imu, duration: 300}
  - {name: offroad_dense_s11, world: offroad_dense, seed: 11, detector: imu, duration: 300}
  - {name: offroad_thick_s9, world: offroad_thick, seed: 9, detector: imu, duration: 300}
  - {name: offroad_dense_s12, world: offroad_dense, seed: 12, detector: imu, duration: 300}
  - {name: offroad_thick_s10, world: offroad_thick, seed: 10, detector: imu, duration: 300}
  - {name: offroad_dense_s13, world: offroad_dense, seed: 13, detector: imu, duration: 300}
  - {name: offroad_thick_s11, world: offroad_thick, seed: 11, detector: imu, duration: 300}
  - {name: offroad_dense_s14, world: offroad_dense, seed: 14, detector: imu, duration: 300}
  - {name: offroad_thick_s12, world: offroad_thick, seed: 12, detector: imu, duration: 300}
  - {name: offroad_dense_s15, world: offroad_dense, seed: 15, detector: imu, duration: 300}
  - {name: offroad_thick_s13, world: offroad_thick, seed: 13, detector: imu, duration: 300}
  - {name: offroad_dense_s16, world: offroad_dense, seed: 16, detector: imu, duration: 300}
  - {name: offroad_thick_s14, world: offroad_thick, seed: 14, detector: imu, duration: 300}
  - {name: offroad_dense_s17, world: offroad_dense, seed: 17, detector: imu, duration: 300}
  - {name: offroad_thick_s15, world: offroad_thick, seed: 15, detector: imu, duration: 300}
  - {name: offroad_dense_s18, world: offroad_dense, seed: 18, detector: imu, duration: 300}
  - {name: offroad_thick_s16, world: offroad_thick, seed: 16, detector: imu, duration: 300}
  - {name: offroad_dense_s19, world: offroad_dense, seed: 19, detector: imu, duration: 300}
  - {name: offroad_thick_s17, world: offroad_thick, seed: 17, detector: imu, duration: 300}
  - {name: offroad_dense_s20, world: offroad_dense, seed: 20, detector: imu, duration: 300}
  - {name: offroad_thick_s18, world: offroad_thick, seed: 18, detector: imu, duration: 300}
  - {name: offroad_dense_s21, world: offroad_dense, seed: 21, detector: imu, duration: 300}
  - {name: offroad_dense_s22, world: offroad_dense, seed: 22, detector: imu, duration: 300}
  - {name: offroad_s1, world: offroad, seed: 1, detector: imu, duration: 300}
  - {name: offroad_s2, world: offroad, seed: 2, detector: imu, duration: 300}
  - {name: offroad_s3, world: offroad, seed: 3, detector: imu, duration: 300}
  - {name: offroad_s4, world: offroad, seed: 4, detector: imu, duration: 300}
  - {name: offroad_s5, world: offroad, seed: 5, detector: imu, duration: 300}
  - {name: offroad_s6, world: offroad, seed: 6, detector: imu, duration: 300}
