# Limit (docs/scenarios.md, Limits): a polygon edge 0.1 mm long.
# expect-key: obstacles[0].polygon[2]
# expect-text: the edge from the previous vertex must be at least 0.001 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - polygon: [[1, 1], [2, 1], [2, 1.0001], [1.5, 2]]
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
