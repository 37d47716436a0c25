# One-robot Track (for single-robot planners such as DR-RRT; docs/results.md). The geometry of the
# track family at N = 32 (docs/scenarios.md): a 0.5 m ring corridor around a 10.2 m x 1 m block. The
# track family needs robots in pairs, so this file lists the geometry explicitly; the robot goes from
# the top straight near the left end to the bottom straight near the right end, half-way round the ring
# either way.
name: track_1robot
description: One robot goes half-way round a 0.5 m ring corridor, from the top-left to the bottom-right.
dimension: 2
bounds: {min: [-5.6, -1.0], max: [5.6, 1.0]}
obstacles:
  - box: {min: [-5.1, -0.5], max: [5.1, 0.5]}
goal_tolerance: 0.05
robots:
  - name: robot
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-4.5, 0.75, 0.0]
    goal: [4.5, -0.75, 0.0]
