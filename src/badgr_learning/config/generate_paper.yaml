# The paper's volume of data from the simulator: 42 h of sim time (the paper trained on 42 h, 720,000
# datapoints at 4 Hz minus the resets), with its 170-degree fisheye camera; urban worlds with the LIDAR
# detector, off-road with the IMU detector (the paper's choices). The training world seeds of
# collect_plan_sim.yaml (urban 1-40, offroad 1-6, offroad_dense 1-8 and 11-12); the experiments use seeds
# >= 100 and the improve loop offroad_dense 9-10, so none of them is trained on.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_paper.yaml \
#       --out DATA/paper --jobs 2
# 40 x 2160 s (24 h) + 6 x 7200 s (12 h) + 10 x 2160 s (6 h) = 42 h.
camera: fisheye
worlds:
  - {world: urban, seeds: "1-40", detector: lidar, duration_s: 2160}
  - {world: offroad, seeds: "1-6", detector: imu, duration_s: 7200}
  - {world: offroad_dense, seeds: "1-8, 11-12", detector: imu, duration_s: 2160}
