# scenarios/manlift_facade with raster passes (issue 25): the manlift paints the four facades with
# a 0.3 m roller in parallel passes (20 % overlap: 0.24 m line spacing), the tool 1 m off the wall
# on its normal; placements as in points mode. Units: m, rad, s.
name: manlift_facade_raster
robot: ../../robots/manlift/robot.yaml
seed: 1
environment:
  - name: building
    box: {size: [24, 12, 20]}
    xyz: [0, 0, 10]
targets:
  # rectangles: normal = +z of their frame, so rpy turns +z onto the facade's outward normal
  - name: front_left
    rectangle: {size: [6, 8]}
    xyz: [-6, -6.01, 12]
    rpy: [1.5707963, 0, 0]
  - name: front_right
    rectangle: {size: [6, 8]}
    xyz: [6, -6.01, 12]
    rpy: [1.5707963, 0, 0]
  - name: back_left
    rectangle: {size: [6, 8]}
    xyz: [-6, 6.01, 12]
    rpy: [-1.5707963, 0, 0]
  - name: back_right
    rectangle: {size: [6, 8]}
    xyz: [6, 6.01, 12]
    rpy: [-1.5707963, 0, 0]
placements:
  grid:
    - {min: [-12, -20], max: [12, -10], spacing: 3, yaw_count: 8}
    - {min: [-12, 10], max: [12, 20], spacing: 3, yaw_count: 8}
task:
  process: raster
  process_width: 0.3       # paint roller across the pass
  overlap: 0.2
  process_speed: 0.5       # roller speed along the wall
  coverage_radius: 1.5     # spray footprint radius
  normal_tolerance: 0.35   # tool axis vs inward facade normal
  standoff: 1.0            # nozzle focus 1 m ahead of the basket rail
algorithm:
  target_points: 400
  lambda: 0.02
  n_guards: 10
  f_max: 10
  edge_time_limit: 1.0
reachability:
  resolution: 0.5
  samples: 3000000        # ~99 % of the filled voxels (docs/benchmarks.md)
  directions: 48
