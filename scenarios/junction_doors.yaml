# Junction room with several doors: a 3 x 3 m room with four 0.5 m doors (west, east, and two in the
# north wall), each leading into a single-file corridor. The corridor robots swap: west <-> east (two
# each, in order) and the two north corridors swap. Every pass happens inside the room.
name: junction_doors
description: Six robots swap single-file corridors through a room with four doors.
dimension: 2
bounds: {min: [-5.5, -2.0], max: [5.5, 5.5]}
obstacles:
  - box: {min: [-5.5, -2.0], max: [-1.5, -0.25]}
  - box: {min: [-5.5, 0.25], max: [-1.5, 5.5]}
  - box: {min: [1.5, -2.0], max: [5.5, -0.25]}
  - box: {min: [1.5, 0.25], max: [5.5, 5.5]}
  - box: {min: [-1.5, -2.0], max: [1.5, -1.5]}
  - box: {min: [-1.5, 1.5], max: [-1.0, 5.5]}
  - box: {min: [-0.5, 1.5], max: [0.5, 5.5]}
  - box: {min: [1.0, 1.5], max: [1.5, 5.5]}
goal_tolerance: 0.05
robots:
  - name: W1
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-5.0, 0.0, 0.0]
    goal: [4.2, 0.0, 0.0]
  - name: W2
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-4.2, 0.0, 0.0]
    goal: [5.0, 0.0, 0.0]
  - name: E1
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [5.0, 0.0, 3.14159]
    goal: [-4.2, 0.0, 3.14159]
  - name: E2
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [4.2, 0.0, 3.14159]
    goal: [-5.0, 0.0, 3.14159]
  - name: N1
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-0.75, 5.0, -1.5708]
    goal: [0.75, 5.0, -1.5708]
  - name: N2
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [0.75, 5.0, -1.5708]
    goal: [-0.75, 5.0, -1.5708]
