# TIAGo wiping a car hood on a stand (issue 21): a doubly curved 1.4 m x 1.0 m sheet, 0.75 to
# 0.94 m high (hood.stl, written by make_hood.py beside this file), standing on a box. The robot
# is PAL's TIAGo from the shared models folder beside the project (robots/tiago/README.md; the
# model is not in this repository). Units: m, rad.
name: tiago_hood
robot: ../../robots/tiago/robot.yaml
seed: 1
environment:
  - name: stand                # the hood rests on it; its top lies 5 cm below the lowest corner
    box: {size: [0.9, 0.6, 0.7]}
    xyz: [0, 0, 0.35]
targets:
  - name: hood                 # a mesh target is a solid obstacle as well (the sheet itself)
    mesh: hood.stl
placements:
  # Strips 1 to 11 cm from the hood's outline (the base is a disc of radius 0.25 m) along its
  # front and rear edges and both sides, 4 headings each: 448 poses.
  grid:
    - {min: [-0.8, -0.86], max: [0.8, -0.76], spacing: 0.1, yaw_count: 4}
    - {min: [-0.8, 0.76], max: [0.8, 0.86], spacing: 0.1, yaw_count: 4}
    - {min: [-1.06, -0.5], max: [-0.96, 0.5], spacing: 0.1, yaw_count: 4}
    - {min: [0.96, -0.5], max: [1.06, 0.5], spacing: 0.1, yaw_count: 4}
task:
  coverage_radius: 0.1
  normal_tolerance: 0.5
  standoff: 0.02               # wiping sponge: its face 2 cm beyond the flange (not modelled)
algorithm:
  target_points: 300
  simplification_steps: 20   # shortcut attempts per edge, as fetch_table (paper: 38 s -> 24 s)
reachability:
  # Coarse, as scenarios/fetch_table: mode paper's relation needs a map, mode best only its reach
  # bound (reached voxels dilated by one voxel).
  resolution: 0.06
  samples: 200000
  directions: 32
