# Bad input: a URDF whose collision shape is a mesh.
# expect-key: robots[0].geometry.file
# expect-text: meshes are not supported
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: urdf, file: robots/mesh.urdf}  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
