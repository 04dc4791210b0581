# scenarios/tiago_hood with raster passes (issue 25): TIAGo wipes the curved hood with a 0.1 m
# sponge in parallel passes (20 % overlap). The hood mesh and the robot are those of
# scenarios/tiago_hood (the robot from the shared models folder). Units: m, rad, s.
name: tiago_hood_raster
robot: ../../robots/tiago/robot.yaml
seed: 1
environment:
  - name: stand                # the hood rests on it; its top lies 5 cm below the lowest corner
    box: {size: [0.9, 0.6, 0.7]}
    xyz: [0, 0, 0.35]
targets:
  - name: hood                 # a mesh target is a solid obstacle as well (the sheet itself)
    mesh: ../tiago_hood/hood.stl
placements:
  # Strips 1 to 11 cm from the hood's outline (the base is a disc of radius 0.25 m) along its
  # front and rear edges and both sides, 4 headings each: 448 poses.
  grid:
    - {min: [-0.8, -0.86], max: [0.8, -0.76], spacing: 0.1, yaw_count: 4}
    - {min: [-0.8, 0.76], max: [0.8, 0.86], spacing: 0.1, yaw_count: 4}
    - {min: [-1.06, -0.5], max: [-0.96, 0.5], spacing: 0.1, yaw_count: 4}
    - {min: [0.96, -0.5], max: [1.06, 0.5], spacing: 0.1, yaw_count: 4}
task:
  process: raster
  process_width: 0.1       # wiping sponge across the pass
  overlap: 0.2
  process_speed: 0.1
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
