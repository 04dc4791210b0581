# A small scenario for the end-to-end tests: one short table, few poses, few points.
name: small_humanoid
robot: ../../robots/humanoid/robot.yaml
seed: 3
environment:
  - name: table
    box: {size: [0.8, 0.6, 0.8]}
    xyz: [0, 0, 0.4]
targets:
  - name: table_top
    rectangle: {size: [0.6, 0.3]}
    xyz: [0, 0, 0.801]
placements:
  poses: [[0, -0.75, 0], [0.2, -0.75, 0], [-0.2, -0.75, 0], [0, 0.75, 3.14159265]]
task:
  coverage_radius: 0.1
  normal_tolerance: 0.6
  standoff: 0.05
algorithm:
  target_points: 60
  lambda: 0.02
  n_guards: 6
  f_max: 6
  edge_time_limit: 10.0   # generous: the per-edge sample budget ends searches deterministically
reachability:
  resolution: 0.08
  samples: 100000
  directions: 32
