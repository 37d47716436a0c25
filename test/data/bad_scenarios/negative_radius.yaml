# Bad input: a negative robot radius.
# expect-key: robots[0].geometry.radius
# expect-text: must be positive
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry:
      type: disc
      radius: -0.15  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
