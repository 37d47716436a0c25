# Limit (docs/scenarios.md, Limits): a workspace 15 km long.
# expect-key: bounds.max
# expect-text: the size along x must be at most 10000 m
dimension: 2
bounds: {min: [-7500, 0], max: [7500, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
