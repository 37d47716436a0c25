# Junction room, T: three 0.5 m wide, 4 m long arms (west, east, south) meet in a 1.6 x 1.6 m room at
# the top wall. The two west robots and the east robot swap sides and the south robot goes west: robots
# pass each other only in the room.
name: junction_t
description: Four robots swap arms of a T of single-file corridors through a small room at the junction.
dimension: 2
bounds: {min: [-4.8, -4.8], max: [4.8, 1.0]}
obstacles:
  - box: {min: [-4.8, -4.8], max: [-0.8, -0.25]}
  - box: {min: [-0.8, -4.8], max: [-0.25, -0.6]}
  - box: {min: [0.8, -4.8], max: [4.8, -0.25]}
  - box: {min: [0.25, -4.8], max: [0.8, -0.6]}
  - box: {min: [-4.8, 0.25], max: [-0.8, 1.0]}
  - box: {min: [0.8, 0.25], max: [4.8, 1.0]}
goal_tolerance: 0.05
robots:
  - name: W1
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-4.4, 0.0, 0.0]
    goal: [3.6, 0.0, 0.0]
  - name: W2
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-3.6, 0.0, 0.0]
    goal: [4.4, 0.0, 0.0]
  - name: E
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [4.4, 0.0, 3.14159]
    goal: [-3.6, 0.0, 3.14159]
  - name: S
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [0.0, -4.4, 1.5708]
    goal: [-4.4, 0.0, 3.14159]
