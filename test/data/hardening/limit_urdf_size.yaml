# Limit (docs/scenarios.md, Limits): a URDF cylinder of radius 100 km.
# expect-key: robots[0].geometry.file
# expect-text: the collision radius must be at most 1000 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: urdf, file: robots/huge.urdf}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
