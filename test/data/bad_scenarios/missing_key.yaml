# Bad input: a robot without a goal (the error points at the robot's mapping).
# expect-key: robots[0].goal
# expect-text: missing required key 'goal'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a  # <- error
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
