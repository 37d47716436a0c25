# Bad input: bounds whose max is below their min.
# expect-key: bounds.max
# expect-text: size along y must be positive
dimension: 2
bounds:
  min: [0, 0]
  max: [4, -4]  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
