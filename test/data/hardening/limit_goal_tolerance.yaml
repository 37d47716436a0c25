# Limit (docs/scenarios.md, Limits): a goal tolerance of 1 nm.
# expect-key: goal_tolerance
# expect-text: must be at least 1e-06 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
goal_tolerance: 1e-9
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
