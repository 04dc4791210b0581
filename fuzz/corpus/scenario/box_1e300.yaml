# Issue 22: a 1e300 m environment box aborted the plan in FCL's GJK (now a range error).
robot: ../../robots/humanoid/robot.yaml
environment: [{box: {size: [1.0e300, 1.0e300, 1.0e300]}, xyz: [0, 3, 0], clearance: 0.1}]
targets: [{rectangle: {size: [1, 1.0e30]}, xyz: [0, 0, 0.8]}]
placements: {poses: [[0, -0.75, 0]], grid: [{min: [-1.0e4, -1.0e4], max: [1.0e4, 1.0e4], spacing: 10000, yaw_offset: 1.0e30}]}
