# The paper's manlift scenario (Section IV-A, Fig. 5, Tables I-II): a building with four separate
# target surfaces, two on the front and two symmetric ones on the back; placement poses on the
# ground around it. Units: m, rad.
name: manlift_facade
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
