# Bad input: a number where a mapping is expected.
# expect-key: bounds
# expect-text: expected a mapping
dimension: 2
bounds: 5  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
