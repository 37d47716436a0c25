# Bad input: a URDF file that does not exist.
# expect-key: robots[0].geometry.file
# expect-text: URDF file not found
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry:
      type: urdf
      file: robots/no_such_robot.urdf  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
