# Hallway, Flow variant (CDR-RRT paper, Fig. 4b): the tunnel of hallway_cross.yaml; all N robots
# start in the left bay and must move to the right bay, in single file through the tunnel.
name: hallway_flow
description: N robots move from the left bay to the right bay through a single-file 0.5 m x 8 m tunnel.
goal_tolerance: 0.05
family:
  type: hallway_flow
  robots: {min: 2, max: 16, step: 1, default: 2}
  robot:
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
  parameters:
    hallway_length: 8.0
    hallway_width: 0.5
    robot_spacing: 0.8
    bay_rows: 4
