# Limit (docs/scenarios.md, Limits): a robot at 10 um/s.
# expect-key: robots[0].max_speed
# expect-text: must be at least 0.001 m/s
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, max_speed: 0.00001, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
