# Bad input: no robots.
# expect-key: robots
# expect-text: at least one robot
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots: []  # <- error
