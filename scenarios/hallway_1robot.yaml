# One-robot Hallway (for single-robot planners such as DR-RRT; docs/results.md). The geometry of the
# hallway_cross family at N = 2 (docs/scenarios.md): an 8 m long, 0.5 m wide tunnel between two
# 2.4 m x 4 m bays. The hallway families need at least two robots, so this file lists the geometry
# explicitly; the robot crosses from the far top corner of the left bay to the far bottom corner of the
# right one, so no straight line joins start and goal.
name: hallway_1robot
description: One robot crosses from a corner of the left bay through a 0.5 m x 8 m tunnel to the opposite corner of the right bay.
dimension: 2
bounds: {min: [-6.4, -2.0], max: [6.4, 2.0]}
obstacles:
  - box: {min: [-4.0, 0.25], max: [4.0, 2.0]}
  - box: {min: [-4.0, -2.0], max: [4.0, -0.25]}
goal_tolerance: 0.05
robots:
  - name: robot
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-6.0, 1.6, 0.0]
    goal: [6.0, -1.6, 0.0]
