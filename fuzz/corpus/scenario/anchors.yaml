# YAML features the key checks must see through: anchors, aliases, merge keys, flow and block.
robot: &r ../../robots/humanoid/robot.yaml
targets: [{name: a, rectangle: {size: &s [0.6, 0.3]}, xyz: [0, 0, 0.8]},
          {name: b, rectangle: {size: *s}, xyz: [0, 1, 0.8]}]
placements: {poses: [[0, -0.75, 0]]}
task: &t {coverage_radius: 0.1}
algorithm:
  target_points: 10
reachability: {resolution: 0.1, samples: 1000}
