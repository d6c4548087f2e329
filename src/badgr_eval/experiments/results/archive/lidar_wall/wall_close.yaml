# The LIDAR policy started close enough to sim_wall_lidar.test's wall that both turns are blocked at once (the
# second start gives the trapped episode's message of wall_start.yaml): with the recovery's back-up and
# without it (the paper's rotate-only policy). Results: backup_close/ (doc/measurements.md).
#   rosrun badgr_eval run $(rospack find badgr_eval)/experiments/results/archive/lidar_wall/wall_close.yaml --out DIR --jobs 1
name: wall_close_start
runs: 3
sim_time_cap_s: 60
rtf: 1
detectors: false
worlds:
  - world: ../../../../../badgr/test/worlds/wall_goal.yaml
    pairs:
      - {start: [-3.40, 0.0, 0.0], goal: [4.0, 0.0]}
      - {start: [-3.40, -0.5, -0.6], goal: [4.0, 0.0]}
methods:
  - {name: lidar, policy: lidar}
  - {name: lidar_rotate_only, policy: lidar, planner: {recovery_backup_m: 0.0}}
