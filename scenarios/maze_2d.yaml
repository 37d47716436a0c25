# Maze 2D (one robot; DR-RRT's benchmark, docs/results.md): a 12 m x 9.2 m serpentine of five 1.2 m
# lanes separated by 0.8 m thick walls. Consecutive lanes are joined by 0.5 m wide, 0.8 m long tunnels
# at alternating ends, so the way from the bottom-left corner to the top-right one turns back four
# times. The middle lane has a chicane (two baffles leaving 0.5 m gaps, first at the top, then at the
# bottom), two walls have 0.5 m deep dead-end alcoves, and an island splits the top lane into two 0.5 m
# corridors. A 0.3 m disc has 0.2 m of play in every narrow passage.
name: maze_2d
description: One robot threads a five-lane serpentine with 0.5 m tunnels at alternating ends, a chicane, alcoves and a split lane.
dimension: 2
bounds: {min: [0.0, 0.0], max: [12.0, 9.2]}
obstacles:
  # Wall between lanes 0 and 1 (tunnel at the right), with an alcove opening into lane 1.
  - box: {min: [0.0, 1.2], max: [3.0, 2.0]}
  - box: {min: [3.0, 1.2], max: [3.5, 1.5]}
  - box: {min: [3.5, 1.2], max: [11.5, 2.0]}
  # Wall between lanes 1 and 2 (tunnel at the left).
  - box: {min: [0.5, 3.2], max: [12.0, 4.0]}
  # Wall between lanes 2 and 3 (tunnel at the right), with an alcove opening into lane 3.
  - box: {min: [0.0, 5.2], max: [8.0, 6.0]}
  - box: {min: [8.0, 5.2], max: [8.5, 5.5]}
  - box: {min: [8.5, 5.2], max: [11.5, 6.0]}
  # Wall between lanes 3 and 4 (tunnel at the left).
  - box: {min: [0.5, 7.2], max: [12.0, 8.0]}
  # Chicane in lane 2: the first baffle leaves a gap above, the second a gap below.
  - box: {min: [5.8, 4.0], max: [6.2, 4.7]}
  - box: {min: [6.8, 4.5], max: [7.2, 5.2]}
  # Island in lane 4: two parallel 0.5 m corridors.
  - box: {min: [4.0, 8.5], max: [8.0, 8.7]}
goal_tolerance: 0.05
robots:
  - name: robot
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [0.6, 0.6, 0.0]
    goal: [11.4, 8.6, 0.0]
