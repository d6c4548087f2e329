name: wall_path
type: wall
seed: 0
size_m: [12.0, 12.0]
resolution_m: 0.1
start: {x: -2.5, y: 1.5, yaw: 0.0}
terrain:
  base: concrete
  regions: []
  roughness_m: {concrete: 0.0, grass: 0.02, tall_grass: 0.006, thick_grass: 0.008,
    dirt: 0.006}
obstacles:
- name: perimeter_n
  kind: wall
  shape: box
  pos: [0.0, 6.1, 0.5]
  size: [6.2, 0.1, 0.5]
  yaw: 0.0
  rgba: [0.62, 0.6, 0.58, 1.0]
- name: perimeter_s
  kind: wall
  shape: box
  pos: [0.0, -6.1, 0.5]
  size: [6.2, 0.1, 0.5]
  yaw: 0.0
  rgba: [0.62, 0.6, 0.58, 1.0]
- name: perimeter_e
  kind: wall
  shape: box
  pos: [6.1, 0.0, 0.5]
  size: [0.1, 6.0, 0.5]
  yaw: 0.0
  rgba: [0.62, 0.6, 0.58, 1.0]
- name: perimeter_w
  kind: wall
  shape: box
  pos: [-6.1, 0.0, 0.5]
  size: [0.1, 6.0, 0.5]
  yaw: 0.0
  rgba: [0.62, 0.6, 0.58, 1.0]
- name: wall
  kind: wall
  shape: box
  pos: [3.1, 0.0, 0.5]
  size: [0.1, 3.0, 0.5]
  yaw: 0.0
  rgba: [0.62, 0.6, 0.58, 1.0]
tall_grass: []
