# Bad input: a disc robot in a 3D scenario.
# expect-key: robots[0].geometry.type
# expect-text: use 'sphere' in 3D
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
robots:
  - name: a
    geometry:
      type: disc  # <- error
      radius: 0.15
    start: [1, 1, 1]
    goal: [3, 3, 3]
