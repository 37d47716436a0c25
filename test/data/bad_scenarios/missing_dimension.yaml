# Bad input: no dimension (no silent default).
# expect-key: dimension
# expect-text: missing required key 'dimension'
bounds: {min: [0, 0], max: [4, 4]}  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
