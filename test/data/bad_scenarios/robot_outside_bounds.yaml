# Bad input: a goal outside the workspace.
# expect-key: robots[0].goal
# expect-text: outside the workspace bounds
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [5, 3, 0]  # <- error
