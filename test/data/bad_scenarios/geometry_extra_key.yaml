# Bad input: a key that does not belong to the geometry type.
# expect-key: robots[0].geometry.length
# expect-text: does not apply to geometry type 'disc'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry:
      type: disc
      radius: 0.15
      length: 0.2  # <- error
    start: [1, 1, 0]
    goal: [3, 3, 0]
