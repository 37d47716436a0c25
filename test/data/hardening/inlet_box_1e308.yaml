# Regression (issue 11): a box max of 1e308 was accepted and cdr_plan died with SIGSEGV. Now beyond the
# coordinate limit (and the collision checker clips obstacles to the bounds: test_collision_checker).
# expect-key: obstacles[0].box.max[0]
# expect-text: must be at most 10000 m
# Inlet (CDR-RRT paper, Fig. 4c; geometry from the authors' environment, see docs/scenarios.md).
# A 0.5 m wide, 12.5 m long corridor along the top with a 0.5 m wide, 3 m deep inlet in its middle.
# The two robots swap ends of the corridor; one of them must duck into the inlet to let the other pass.
name: inlet
description: Two robots swap ends of a 0.5 m corridor; one must duck into the central inlet.
dimension: 2
bounds: {min: [-6.25, -2.0], max: [6.25, 1.5]}
obstacles:
  - box: {min: [-6.25, -2.0], max: [1e308, 1.0]}
  - box: {min: [0.25, -2.0], max: [6.25, 1.0]}
goal_tolerance: 0.05
robots:
  - name: A
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [-6.0, 1.25, 0.0]
    goal: [6.0, 1.25, 0.0]
  - name: B
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
    start: [6.0, 1.25, 0.0]
    goal: [-6.0, 1.25, 0.0]
