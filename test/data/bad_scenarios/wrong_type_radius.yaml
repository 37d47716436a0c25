# Bad input: a string where a number is expected.
# expect-key: robots[0].geometry.radius
# expect-text: expected a number
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry:
      type: disc
      radius: big  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
