# Regression (issue 11): tunnel_width 2^32 + 1 hung cdr_skeleton and cdr_plan.
# expect-key: family.parameters.tunnel_width
# expect-text: must be at most 10000 m
# Maze Cross (CDR-RRT paper, Fig. 5b): 3D. A solid 7 x 3.5 x 3.5 m block pierced by a single-file
# 0.5 m square tunnel with 8 turns through all three axes, between two open 2 m bays. N/2 sphere robots
# on the left and N/2 on the right swap bays through the tunnel. The obstacles are face-sharing boxes
# that fill the block except the tunnel, so the free space is one connected region with no inner void.
name: maze_cross_3d
description: Two groups of sphere robots swap bays through a single-file 3D maze tunnel.
goal_tolerance: 0.05
family:
  type: maze_cross_3d
  robots: {min: 2, max: 18, step: 2, default: 2}
  robot:
    geometry: {type: sphere, radius: 0.15}
    max_speed: 1.0
  parameters:
    tunnel_width: 4294967297
    bay_depth: 2.0
    robot_spacing: 0.8
