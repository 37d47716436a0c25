# Limit (docs/scenarios.md, Limits): a cylinder robot 2 km long.
# expect-key: robots[0].geometry.length
# expect-text: must be at most 1000 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: cylinder, radius: 0.15, length: 2000}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
