# A small generate plan: one urban world (LIDAR detector) and one off-road world (IMU detector), 60 s of
# sim time each; the tests' and `make bench B=generate`'s kind of run.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_smoke.yaml --out DATA/smoke
# Keys: badgr_learning.generate.plan (README "Generate").
camera: pinhole
duration_s: 60
worlds:
  - {world: urban, seeds: [1], detector: lidar}
  - {world: offroad, seeds: [1], detector: imu}
