# Bad input: two robots overlapping at their starts.
# expect-key: robots[1].start
# expect-text: overlaps the start of robots[0] 'a'
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - name: a
    geometry: {type: disc, radius: 0.15}
    start: [1, 1, 0]
    goal: [3, 3, 0]
  - name: b
    geometry: {type: disc, radius: 0.15}
    start: [1.2, 1.1, 0]  # <- error
    goal: [3, 1, 0]
