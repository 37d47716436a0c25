# A team with URDF robots: an iCreate-like base (a cylinder), a rectangular cart (a box, so its yaw
# matters) and a plain disc, in a room with a hexagonal pillar and a wall segment. Each robot crosses
# the room to the opposite side.
name: mixed_team
description: Three different robots (two read from URDF) cross a room with a pillar and a wall.
dimension: 2
bounds: {min: [0.0, 0.0], max: [6.0, 4.0]}
obstacles:
  - polygon: [[2.6, 1.5], [3.4, 1.5], [3.8, 2.0], [3.4, 2.5], [2.6, 2.5], [2.2, 2.0]]
  - box: {min: [4.8, 2.8], max: [5.0, 4.0]}
goal_tolerance: 0.05
robots:
  - name: icreate
    geometry: {type: urdf, file: robots/icreate.urdf}
    max_speed: 0.5
    start: [0.5, 0.5, 0.0]
    goal: [5.5, 3.5, 1.5708]
  - name: cart
    geometry: {type: urdf, file: robots/cart.urdf}
    max_speed: 1.0
    start: [0.6, 3.4, 0.0]
    goal: [5.4, 0.6, 3.14159]
  - name: disc
    geometry: {type: disc, radius: 0.15}
    start: [3.0, 0.5, 0.0]
    goal: [3.0, 3.5, 0.0]
