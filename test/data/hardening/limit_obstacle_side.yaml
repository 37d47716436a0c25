# Limit (docs/scenarios.md, Limits): a box obstacle 0.1 mm thick.
# expect-key: obstacles[0].box.max
# expect-text: the size along y must be at least 0.001 m (obstacle features are at least 1 mm)
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - box: {min: [1, 2], max: [3, 2.0001]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
