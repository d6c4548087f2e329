# The LIDAR policy in sim_wall_lidar.test's world from the test's start, as runner episodes (doc/measurements.md,
# "The LIDAR policy and the wall"). rotate_only_start/: 15 runs (seeds 0-14) before the recovery's back-up
# (b8ff44e; the same as `planner: {recovery_backup_m: 0}`), one trapped in front of the wall; backup_start/:
# 12 runs with it (runs: 12), all reached the goal.
#   rosrun badgr_eval run $(rospack find badgr_eval)/experiments/results/archive/lidar_wall/wall_start.yaml --out DIR --jobs 1
name: wall_lidar_flake
runs: 15
sim_time_cap_s: 60
rtf: 1
detectors: false
worlds:
  - world: ../../../../../badgr/test/worlds/wall_goal.yaml
    pairs:
      - {start: [-6.0, 0.0, 0.0], goal: [4.0, 0.0]}
methods:
  - {name: lidar, policy: lidar}
