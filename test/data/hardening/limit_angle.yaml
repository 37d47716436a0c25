# Limit (docs/scenarios.md, Limits): a yaw of a million radians.
# expect-key: robots[0].start[2]
# expect-text: must be at most 1000 rad (angles are within +-1000 rad)
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [0.5, 0.5, 1e6], goal: [3, 3, 0]}
