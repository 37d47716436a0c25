# Track (CDR-RRT paper, Fig. 4d): a 0.5 m ring corridor around a central block; N/2 robots on the top
# straight and N/2 on the bottom straight swap by a half-turn of the whole team, all moving the same
# way round (the corridor is too narrow to overtake). The ring's straights grow with N.
name: track
description: N robots on a single-file ring swap top and bottom by all moving the same way round.
goal_tolerance: 0.05
family:
  type: track
  robots: {min: 2, max: 256, step: 2, default: 2}
  robot:
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
  parameters:
    corridor_width: 0.5
    robot_spacing: 0.6
    center_height: 1.0
