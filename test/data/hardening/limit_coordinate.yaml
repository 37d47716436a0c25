# Limit (docs/scenarios.md, Limits): a start 20 km out.
# expect-key: robots[0].start[0]
# expect-text: must be at most 10000 m (coordinates lie within +-10 km), got 20000 m
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [20000, 0.5, 0], goal: [3, 3, 0]}
