# Bad input: not valid YAML (an unclosed flow sequence).
# expect-key: malformed YAML
# expect-text: malformed YAML
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0, goal: [3, 3, 0]}  # <- error
