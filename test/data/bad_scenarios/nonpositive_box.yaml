# Bad input: an obstacle box with zero width.
# expect-key: obstacles[1].box.max
# expect-text: size along x must be positive
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - box: {min: [1, 1], max: [1.5, 1.5]}
  - box:
      min: [2, 2]
      max: [2, 3]  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3.5, 3.5, 0]}
