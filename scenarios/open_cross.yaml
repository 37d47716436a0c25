# Open Cross (CDR-RRT paper, Fig. 5a): an empty square room. ceil(N/2) robots cross from left to right,
# floor(N/2) from top to bottom, through each other in the middle. The room grows with N.
name: open_cross
description: An open room; one group crosses left to right, the other top to bottom.
goal_tolerance: 0.05
family:
  type: open_cross
  robots: {min: 2, max: 64, step: 1, default: 2}
  robot:
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
  parameters:
    robot_spacing: 1.0
    border: 2.0
    edge_margin: 0.5
