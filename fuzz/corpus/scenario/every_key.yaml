name: every_key
robot: ../../tests/report/fixtures/mesh_arm/robot/robot.yaml
seed: 7
environment:
  - {name: table, box: {size: [0.4, 0.4, 0.4]}, xyz: [1.0, 0, 0.2], rpy: [0, 0, 0.1]}
  - {name: body, mesh: ../../tests/report/fixtures/mesh_arm/robot/meshes/body.stl, scale: [1, -1, 1], xyz: [0, 1, 0]}
targets:
  - {name: top, rectangle: {size: [0.3, 0.3]}, xyz: [1.0, 0, 0.401], obstacle: true}
  - {name: side, part: table}
  - {name: m, mesh: ../../tests/report/fixtures/mesh_arm/robot/meshes/body.stl, obstacle: false, xyz: [2, 0, 0]}
  - {name: b, box: {size: [0.1, 0.2, 0.3]}, xyz: [0, -1, 0.15]}
placements:
  poses: [[0, 0, 0], [0.1, 0, 1.5]]
  grid:
    - {min: [-0.5, -0.5], max: [0.5, 0.5], spacing: 0.25, yaw_count: 2, yaw_offset: 0.3}
task: {coverage_radius: 0.1, normal_tolerance: 0.35, standoff: 0.02, clearance: 0.01}
algorithm:
  target_points: 40
  lambda: 0.05
  orientation_aware: true
  n_guards: 4
  f_max: 4
  edge_time_limit: 1.0
  simplification_steps: 5
  max_placements: 3
  coverage_target: 0.9
  edge_max_samples: 1000
  edge_check_step: 0.02
  mode: paper
  selector: greedy
  relation: map_oriented
  improve: none
  edges: birrt_eager
  tour: mst
  shortcut_cost: joint
  prune_guards: false
  reach_dilation: 0
  verify_ik_attempts: 2
  prune_redundant: false
  ilp_time_limit: 1.0
reachability: {path: map.pcrm, resolution: 0.1, samples: 5000, directions: 16, seed: 2}
