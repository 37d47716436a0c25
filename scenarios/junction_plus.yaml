# Junction room, plus: four 0.5 m wide, 4 m long arms meet in a 2 x 2 m open room. Each robot goes to the
# end of the opposite arm, so all four must pass each other in the room (the arms are single file).
name: junction_plus
description: Four robots cross through a small open room where four single-file arms meet.
dimension: 2
bounds: {min: [-5.0, -5.0], max: [5.0, 5.0]}
obstacles:
  - box: {min: [1.0, 0.25], max: [5.0, 5.0]}
  - box: {min: [0.25, 1.0], max: [1.0, 5.0]}
  - box: {min: [-5.0, 0.25], max: [-1.0, 5.0]}
  - box: {min: [-1.0, 1.0], max: [-0.25, 5.0]}
  - box: {min: [-5.0, -5.0], max: [-1.0, -0.25]}
  - box: {min: [-1.0, -5.0], max: [-0.25, -1.0]}
  - box: {min: [1.0, -5.0], max: [5.0, -0.25]}
  - box: {min: [0.25, -5.0], max: [1.0, -1.0]}
goal_tolerance: 0.05
robots:
  - name: W
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-4.5, 0.0, 0.0]
    goal: [4.5, 0.0, 0.0]
  - name: E
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [4.5, 0.0, 3.14159]
    goal: [-4.5, 0.0, 3.14159]
  - name: N
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [0.0, 4.5, -1.5708]
    goal: [0.0, -4.5, -1.5708]
  - name: S
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [0.0, -4.5, 1.5708]
    goal: [0.0, 4.5, 1.5708]
