# Bad input: a URDF file that is not valid URDF.
# expect-key: robots[0].geometry.file
# expect-text: not a valid URDF
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: urdf, file: robots/broken.urdf}  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
