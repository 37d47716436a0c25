format: ompl_cdr_plan
version: 1
scenario: "maze_cross_3d"
dimension: 3
makespan: 2
robots:
  - name: "left_0"
    waypoints:  # [t, x, y, z, qw, qx, qy, qz]
      - [0, -4.5, 1.75, 1.75, 1, 0, 0, 0]
      - [2, -3.5, 1.75, 1.75, 0.70710678118654757, 0, 0, 0.70710678118654757]
