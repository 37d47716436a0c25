# Bad input: a 3D pose with four numbers.
# expect-key: robots[0].goal
# expect-text: [x, y, z] or [x, y, z, roll, pitch, yaw]
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
robots:
  - name: a
    geometry: {type: sphere, radius: 0.15}
    start: [1, 1, 1]
    goal: [3, 3, 3, 0]  # <- error
