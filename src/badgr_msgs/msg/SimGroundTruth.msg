# Simulator ground truth, for evaluation only: learning code never reads this.
uint8 TERRAIN_CONCRETE = 0       # smooth path / ground
uint8 TERRAIN_GRASS = 1          # bumpy grass (rough heightfield)
uint8 TERRAIN_TALL_GRASS = 2     # traversable tall grass (LIDAR sees it, no contact)
uint8 TERRAIN_THICK_GRASS = 3    # thick grass: high rolling resistance, robot gets stuck
uint8 TERRAIN_DIRT = 4           # off-road ground

Header header                    # sim time; frame world (x east, y north, origin at the GPS origin)
geometry_msgs/Pose pose          # true pose of base_link in the world frame [m, quaternion]
geometry_msgs/Twist twist        # true body-frame velocity of base_link [m/s, rad/s]
bool in_contact                  # chassis or wheels touch a solid obstacle (not ground) [-]
string contact_geom              # name of the obstacle geom in contact, empty if none [-]
float32 contact_force_n          # normal force of that contact [N]
uint8 terrain                    # TERRAIN_* constant under base_link [-]
bool flipped                     # robot z axis more than 60 deg from vertical [-]
