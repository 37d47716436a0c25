# Limit (docs/scenarios.md, Limits): a robot at 1000 km/s.
# expect-key: robots[0].max_speed
# expect-text: must be at most 1000 m/s (speeds are 1 mm/s .. 1 km/s)
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, max_speed: 1e6, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
