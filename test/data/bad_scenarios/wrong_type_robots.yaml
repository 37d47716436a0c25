# Bad input: a mapping where the list of robots is expected.
# expect-key: robots
# expect-text: expected a sequence
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  name: a  # <- error
  geometry: {type: disc, radius: 0.15}
