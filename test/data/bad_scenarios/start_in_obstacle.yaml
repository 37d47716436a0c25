# Bad input: a start inside an obstacle.
# expect-key: robots[1].start
# expect-text: inside an obstacle
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - polygon: [[1.5, 1.5], [2.5, 1.5], [2.0, 2.5]]
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [0.5, 0.5, 0]
    goal: [3.5, 3.5, 0]
  - name: b
    geometry: {type: disc, radius: 0.15}
    start: [2.0, 1.8, 0]  # <- error
    goal: [3.5, 0.5, 0]
