# Bad input: a misspelt top-level key.
# expect-key: obstacle
# expect-text: unknown key 'obstacle'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacle: []  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
