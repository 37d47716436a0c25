# Bad input: a key given twice.
# expect-key: bounds
# expect-text: duplicate key 'bounds'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
bounds: {min: [0, 0], max: [8, 8]}  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
