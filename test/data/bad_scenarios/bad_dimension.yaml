# Bad input: a dimension that is neither 2 nor 3.
# expect-key: dimension
# expect-text: must be 2 or 3
dimension: 4  # <- error
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
