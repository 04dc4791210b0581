# 4x the humanoid conveyor: four 8 m belts in two pairs, 4800 points, 21 600 candidate poses.
# Generated for the scale benchmark (docs/benchmarks.md); units m, rad.
name: conveyor_4x
robot: ../../robots/humanoid/robot.yaml
seed: 1
environment:
  - name: belt_0a
    box: {size: [8.0, 0.6, 0.8]}
    xyz: [0, 0.0, 0.4]
  - name: belt_0b
    box: {size: [8.0, 0.6, 0.8]}
    xyz: [0, 2.0, 0.4]
  - name: belt_1a
    box: {size: [8.0, 0.6, 0.8]}
    xyz: [0, 5.0, 0.4]
  - name: belt_1b
    box: {size: [8.0, 0.6, 0.8]}
    xyz: [0, 7.0, 0.4]
targets:
  - name: belt_0a_top
    rectangle: {size: [8.0, 0.6]}
    xyz: [0, 0.0, 0.801]
  - name: belt_0b_top
    rectangle: {size: [8.0, 0.6]}
    xyz: [0, 2.0, 0.801]
  - name: belt_1a_top
    rectangle: {size: [8.0, 0.6]}
    xyz: [0, 5.0, 0.801]
  - name: belt_1b_top
    rectangle: {size: [8.0, 0.6]}
    xyz: [0, 7.0, 0.801]
placements:
  grid:
    - {min: [-4.4, -1.1], max: [4.5, -0.7], spacing: 0.1, yaw_count: 8}
    - {min: [-4.4, 0.8], max: [4.5, 1.2], spacing: 0.1, yaw_count: 8}
    - {min: [-4.4, 2.7], max: [4.5, 3.1], spacing: 0.1, yaw_count: 8}
    - {min: [-4.4, 3.9], max: [4.5, 4.3], spacing: 0.1, yaw_count: 8}
    - {min: [-4.4, 5.8], max: [4.5, 6.2], spacing: 0.1, yaw_count: 8}
    - {min: [-4.4, 7.7], max: [4.5, 8.1], spacing: 0.1, yaw_count: 8}
task:
  coverage_radius: 0.1
  normal_tolerance: 0.5
  standoff: 0.05
algorithm:
  target_points: 4800
  lambda: 0.05
  n_guards: 10
  f_max: 10
  edge_time_limit: 1.0
reachability:
  resolution: 0.05
  samples: 2000000
  directions: 48
