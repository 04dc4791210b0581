# scenarios/humanoid_conveyor with raster passes (issue 25): the humanoid wipes both belts with a
# 0.1 m cloth in parallel passes (20 % overlap: 0.08 m line spacing), the hand 5 cm above the belt
# on its normal; placements as in points mode. Units: m, rad, s.
name: humanoid_conveyor_raster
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
  process: raster
  process_width: 0.1       # cloth across the pass
  overlap: 0.2
  process_speed: 0.2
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
