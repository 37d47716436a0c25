# Limit (docs/scenarios.md, Limits): a denormal coordinate.
# expect-key: robots[0].goal[1]
# expect-text: is a denormal number
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 0], goal: [3, 1e-310, 0]}
