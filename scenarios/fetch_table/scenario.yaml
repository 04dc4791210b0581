# Fetch wiping a 1.6 m x 0.8 m table top, 100 % coverage (issue 10): a real mobile manipulator
# from the shared models folder beside the project (robots/fetch/README.md; the model is not in
# this repository). Tested by tests/placement/fetch_table_test.cpp. Units: m, rad.
name: fetch_table
robot: ../../robots/fetch/robot.yaml
seed: 1
environment:
  - name: table
    box: {size: [1.6, 0.8, 0.72]}
    xyz: [0, 0, 0.36]
targets:
  - name: table_top
    rectangle: {size: [1.6, 0.8]}
    xyz: [0, 0, 0.721]        # 1 mm above the table box
placements:
  # Strips 1.3 to 11.3 cm from the table edges (the base is a disc of radius 0.287 m) along both
  # long sides and both ends, 4 headings each (facing the table, away, sideways): 416 poses.
  grid:
    - {min: [-0.8, -0.8], max: [0.8, -0.7], spacing: 0.1, yaw_count: 4}
    - {min: [-0.8, 0.7], max: [0.8, 0.8], spacing: 0.1, yaw_count: 4}
    - {min: [-1.2, -0.4], max: [-1.1, 0.4], spacing: 0.1, yaw_count: 4}
    - {min: [1.1, -0.4], max: [1.2, 0.4], spacing: 0.1, yaw_count: 4}
task:
  coverage_radius: 0.1
  normal_tolerance: 0.5
  standoff: 0.05             # wiping pad: tool focus 5 cm beyond gripper_link (fingertips 2 cm)
algorithm:
  target_points: 250
  simplification_steps: 20   # shortcut attempts per edge: ~25 % faster, ~7 % longer tool path
reachability:
  # Mode best uses the map only for the reach bound (reached voxels dilated by one voxel):
  # a coarse map is enough and builds in ~2 s on 2 cores (`placecover reachmap build`).
  resolution: 0.06
  samples: 200000
  directions: 32
