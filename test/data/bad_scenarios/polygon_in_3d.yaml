# Bad input: a polygon obstacle in 3D.
# expect-key: obstacles[0].polygon
# expect-text: polygons are 2D only
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
obstacles:
  - polygon: [[1, 1], [2, 2], [2, 1]]  # <- error
robots:
  - {name: a, geometry: {type: sphere, radius: 0.15}, start: [0.5, 0.5, 0.5], goal: [3, 3, 3]}
