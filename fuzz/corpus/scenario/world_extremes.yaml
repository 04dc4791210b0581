# Issue 22: the extremes inside the geometry ranges (docs/limits.md), accepted.
robot: ../../robots/humanoid/robot.yaml
environment: [{box: {size: [10000, 10000, 10000]}, xyz: [0, 5001, 0], rpy: [0, 0, 10000], clearance: 10}]
targets: [{rectangle: {size: [10000, 0.001]}, xyz: [-10000, -10000, 10000]}]
placements: {poses: [[-10000, 10000, -10000]]}
