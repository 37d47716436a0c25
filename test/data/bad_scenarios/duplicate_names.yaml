# Bad input: two robots with the same name.
# expect-key: robots[1].name
# expect-text: duplicate robot name 'a'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [3, 3, 0]
  - name: a  # <- error
    geometry: {type: disc, radius: 0.15}
    start: [1, 3, 0]
    goal: [3, 1, 0]
