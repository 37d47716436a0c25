# Bad input: a family file that also lists robots.
# expect-key: robots
# expect-text: not allowed in a family file
family:
  type: open_cross
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
robots:  # <- error
  - {name: a, geometry: {type: disc, radius: 0.15}, start: [1, 1, 0], goal: [3, 3, 0]}
