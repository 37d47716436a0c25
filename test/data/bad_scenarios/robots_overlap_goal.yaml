# Bad input: two robots overlapping at their goals (a box robot's bounding radius counts).
# expect-key: robots[2].goal
# expect-text: overlaps the goal of robots[0] 'a'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [3, 3, 0]
  - name: b
    geometry: {type: disc, radius: 0.15}
    start: [1, 3, 0]
    goal: [1, 2, 0]
  - name: c
    geometry: {type: box, size: [0.4, 0.3]}
    start: [3, 1, 0]
    goal: [3, 3.35, 0]  # <- error
