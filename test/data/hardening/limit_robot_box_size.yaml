# Limit (docs/scenarios.md, Limits): a box robot 10 um thin.
# expect-key: robots[0].geometry.size[1]
# expect-text: must be at least 0.001 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: box, size: [0.5, 0.00001]}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
