# Regression (issue 11): a denormal radius was accepted as positive and hung cdr_plan (6.1 GiB at 40 s).
# expect-key: family.robot.geometry.radius
# expect-text: is a denormal number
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
    geometry: {type: sphere, radius: 1e-320}
    max_speed: 1.0
  parameters:
    tunnel_width: 0.5
    bay_depth: 2.0
    robot_spacing: 0.8
