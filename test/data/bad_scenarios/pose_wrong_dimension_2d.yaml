# Bad input: a 2D pose without its yaw.
# expect-key: robots[1].start
# expect-text: a 2D pose [x, y, yaw]
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [3, 3, 0]
  - name: b
    geometry: {type: disc, radius: 0.15}
    start: [1, 3]  # <- error
    goal: [3, 1, 0]
