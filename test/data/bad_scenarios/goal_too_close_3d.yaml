# Bad input: a 3D goal closer to the floor than the sphere's radius.
# expect-key: robots[0].goal
# expect-text: less than the robot's bounding radius
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
robots:
  - name: a
    geometry: {type: sphere, radius: 0.15}
    start: [1, 1, 1]
    goal: [3, 3, 0.1]  # <- error
