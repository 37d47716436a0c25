# Bad input: a bow-tie polygon.
# expect-key: obstacles[0].polygon
# expect-text: not simple
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - polygon: [[1, 1], [2, 2], [2, 1], [1, 2]]  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
