# Collection plan for the off-road failures the experiments still show (badgr_eval README, "Off-road"): the
# shipped model stalls in thick grass it reads as passable from 1-1.5 m, and hits rocks and trees at the edge
# of grass patches. 5 more offroad_thick worlds (14-22 % thick grass) and 5 more offroad_dense worlds (trees
# and rocks beside tall and thick grass), IMU detector (stuck and impacts), 5 min of sim time per world.
#   rosrun badgr collect_many $(rospack find badgr_learning)/config/collect_plan_offroad_edges.yaml \
#       --data-dir DATA/collect --jobs 1
# Seeds not in collect_plan_sim.yaml / collect_plan_thick.yaml (offroad_dense 9 and 10 belong to the improve
# loop's example); the experiments use seeds >= 100.
rtf: 4
runs:
  - {name: offroad_thick_s9, world: offroad_thick, seed: 9, detector: imu, duration: 300}
  - {name: offroad_dense_s13, world: offroad_dense, seed: 13, detector: imu, duration: 300}
  - {name: offroad_thick_s10, world: offroad_thick, seed: 10, detector: imu, duration: 300}
  - {name: offroad_dense_s14, world: offroad_dense, seed: 14, detector: imu, duration: 300}
  - {name: offroad_thick_s11, world: offroad_thick, seed: 11, detector: imu, duration: 300}
  - {name: offroad_dense_s15, world: offroad_dense, seed: 15, detector: imu, duration: 300}
  - {name: offroad_thick_s12, world: offroad_thick, seed: 12, detector: imu, duration: 300}
  - {name: offroad_dense_s16, world: offroad_dense, seed: 16, detector: imu, duration: 300}
  - {name: offroad_thick_s13, world: offroad_thick, seed: 13, detector: imu, duration: 300}
  - {name: offroad_dense_s17, world: offroad_dense, seed: 17, detector: imu, duration: 300}
