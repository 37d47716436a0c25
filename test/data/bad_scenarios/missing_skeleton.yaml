# Bad input: a skeleton file that does not exist.
# expect-key: skeleton
# expect-text: not found
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
skeleton: no_such.skeleton  # <- error
robots:
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
