# Collection plan for thick grass, the stall that the off-road experiments end in (badgr_eval README) and that
# collect_plan_sim.yaml's worlds rarely show (offroad_dense: 1.5 % of the walk's time in thick grass, 16 stuck
# labels in 50 min; `rosrun badgr_learning events_vs_terrain`). offroad_thick worlds (badgr_sim README) have
# 14-22 % of their ground in thick grass. IMU detector (stuck and impacts), 5 min of sim time per world.
#   rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_thick.yaml \
#       --data-dir DATA/collect --jobs 2
# Seeds 1-8 for training; the experiments use seeds >= 100.
rtf: 4
runs:
  - {name: offroad_thick_s1, world: offroad_thick, seed: 1, detector: imu, duration: 300}
  - {name: offroad_thick_s2, world: offroad_thick, seed: 2, detector: imu, duration: 300}
  - {name: offroad_thick_s3, world: offroad_thick, seed: 3, detector: imu, duration: 300}
  - {name: offroad_thick_s4, world: offroad_thick, seed: 4, detector: imu, duration: 300}
  - {name: offroad_thick_s5, world: offroad_thick, seed: 5, detector: imu, duration: 300}
  - {name: offroad_thick_s6, world: offroad_thick, seed: 6, detector: imu, duration: 300}
  - {name: offroad_thick_s7, world: offroad_thick, seed: 7, detector: imu, duration: 300}
  - {name: offroad_thick_s8, world: offroad_thick, seed: 8, detector: imu, duration: 300}
