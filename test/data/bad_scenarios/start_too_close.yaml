# Bad input: a start closer to an obstacle than the robot's radius.
# expect-key: robots[0].start
# expect-text: less than the robot's bounding radius
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
obstacles:
  - box: {min: [2, 0], max: [3, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1.9, 1, 0]  # <- error
    goal: [0.5, 3, 0]
