# Closed-loop planner test world: flat concrete, 24 x 14 m, perimeter walls; a 4 m wide wall 3 m ahead of
# the start, the goal 7 m behind the wall on the start's line, so driving straight at the goal hits the
# wall and any policy that avoids it has room on both sides (5 m) to go round.
name: wall_goal
type: wall
seed: 0
size_m: [24.0, 14.0]
resolution_m: 0.1
start: {x: -6.0, y: 0.0, yaw: 0.0}
terrain:
  base: concrete
  regions: []
  roughness_m: {concrete: 0.0, grass: 0.02, tall_grass: 0.006, thick_grass: 0.008, dirt: 0.006}
obstacles:
- {name: perimeter_n, kind: wall, shape: box, pos: [0.0, 7.1, 0.5], size: [12.2, 0.1, 0.5], yaw: 0.0, rgba: [0.62, 0.6, 0.58, 1.0]}
- {name: perimeter_s, kind: wall, shape: box, pos: [0.0, -7.1, 0.5], size: [12.2, 0.1, 0.5], yaw: 0.0, rgba: [0.62, 0.6, 0.58, 1.0]}
- {name: perimeter_e, kind: wall, shape: box, pos: [12.1, 0.0, 0.5], size: [0.1, 7.0, 0.5], yaw: 0.0, rgba: [0.62, 0.6, 0.58, 1.0]}
- {name: perimeter_w, kind: wall, shape: box, pos: [-12.1, 0.0, 0.5], size: [0.1, 7.0, 0.5], yaw: 0.0, rgba: [0.62, 0.6, 0.58, 1.0]}
- {name: wall, kind: wall, shape: box, pos: [-2.9, 0.0, 0.5], size: [0.1, 2.0, 0.5], yaw: 0.0, rgba: [0.62, 0.6, 0.58, 1.0]}
tall_grass: []
