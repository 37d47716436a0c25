# Bad input: an infinite coordinate.
# expect-key: obstacles[0].box.max[0]
# expect-text: must be finite
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - box:
      min: [1, 1]
      max: [.inf, 2]  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
