# The paper's ARMAR-III scenario (Section IV-B, Figs. 1 and 6, Table III): two conveyor belts
# larger than the humanoid's workspace, 5400 placement poses around them, 1200 target points.
# Units: m, rad.
name: humanoid_conveyor
robot: ../../robots/humanoid/robot.yaml
seed: 1
environment:
  - name: belt_a
    box: {size: [4.0, 0.6, 0.8]}
    xyz: [0, 0, 0.4]
  - name: belt_b
    box: {size: [4.0, 0.6, 0.8]}
    xyz: [0, 2.0, 0.4]
targets:
  - name: belt_a_top
    rectangle: {size: [4.0, 0.6]}
    xyz: [0, 0, 0.801]
  - name: belt_b_top
    rectangle: {size: [4.0, 0.6]}
    xyz: [0, 2.0, 0.801]
placements:
  # three strips (south of belt A, between the belts, north of belt B): 45 x 5 x 8 yaws each
  grid:
    - {min: [-2.2, -1.1], max: [2.2, -0.7], spacing: 0.1, yaw_count: 8}
    - {min: [-2.2, 0.8], max: [2.2, 1.2], spacing: 0.1, yaw_count: 8}
    - {min: [-2.2, 2.7], max: [2.2, 3.1], spacing: 0.1, yaw_count: 8}
task:
  coverage_radius: 0.1
  normal_tolerance: 0.5
  standoff: 0.05          # the hand hovers 5 cm above the belt (wiping tool length)
algorithm:
  target_points: 1200
  lambda: 0.05
  n_guards: 10
  f_max: 10
  edge_time_limit: 1.0
reachability:
  resolution: 0.05
  samples: 2000000
  directions: 48
