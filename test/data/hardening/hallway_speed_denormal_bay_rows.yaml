# Regression (issue 11): a denormal max_speed with bay_rows 100000 hung cdr_plan past --time.
# expect-key: family.robot.max_speed
# expect-text: is a denormal number
# Hallway, Cross variant (CDR-RRT paper, Fig. 4a): one 0.5 m wide, 8 m long tunnel, in which robots
# cannot pass each other, between two open bays. The left and right groups (N/2 robots each) swap
# bays. The bays grow with N; docs/scenarios.md gives the geometry as a function of N.
name: hallway_cross
description: Two groups of N/2 robots swap open bays through a single-file 0.5 m x 8 m tunnel.
goal_tolerance: 0.05
family:
  type: hallway_cross
  robots: {min: 2, max: 16, step: 2, default: 2}
  robot:
    geometry: {type: disc, radius: 0.15}
    max_speed: 1e-320
  parameters:
    hallway_length: 8.0
    hallway_width: 0.5
    robot_spacing: 0.8
    bay_rows: 100000
