# Limit (docs/scenarios.md, Limits): a workspace 0.1 mm wide.
# expect-key: bounds.max
# expect-text: the size along x must be at least 0.001 m
dimension: 2
bounds: {min: [0, 0], max: [0.0001, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
