# Bad input: a NaN goal tolerance.
# expect-key: goal_tolerance
# expect-text: must be finite
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
goal_tolerance: .nan  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
