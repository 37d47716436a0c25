# Limit (docs/scenarios.md, Limits): a 5 km robot.
# expect-key: robots[0].geometry.radius
# expect-text: must be at most 1000 m (robot sizes are 1 mm .. 1 km)
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 5000}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
