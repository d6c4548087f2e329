# Urban data whose random walk holds its turns (issue #28 item 4): the general model's urban plan
# (generate_general_urban.yaml: the 170-degree fisheye, the LIDAR detector, bumpy threshold 0.12 rad/s) on 60
# world seeds never used elsewhere (400-459) x 300 s, with the angular walk slower and wider: std 0.8 rad/s,
# correlation time 3 s (the collector's default: 0.5 rad/s, 1 s). The default walk holds a turn of 0.8 rad/s
# or more one way through a whole 12-step (3 s) horizon in 0.02 % of its windows, and its windows' mean yaw
# rate exceeds 0.8 rad/s in 0.8 %; this one 4.4 % and 17.6 % (the exact OU process, 4e5 steps), so the
# model sees the hard-turn horizons the planner's samples hold.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_turns_urban.yaml \
#       --out DATA/turns_urban --jobs 2
# 60 x 300 s = 5 h of sim time.
camera: fisheye
duration_s: 300
collector: {angular_std_radps: 0.8, angular_tau_s: 3.0}
worlds:
  - {world: urban, seeds: "400-459", detector: lidar}
export:
  bumpy_threshold_radps: 0.12
