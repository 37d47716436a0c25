# Bad input: a misspelt key inside a robot.
# expect-key: robots[1].maxspeed
# expect-text: unknown key 'maxspeed'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [3, 3, 0]
  - name: b
    geometry: {type: disc, radius: 0.15}
    maxspeed: 2.0  # <- error
    start: [1, 3, 0]
    goal: [3, 1, 0]
