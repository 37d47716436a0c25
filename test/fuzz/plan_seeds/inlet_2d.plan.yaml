# ompl_cdr plan: per robot, timed waypoints; linear motion between waypoints.
format: ompl_cdr_plan
version: 1
scenario: "inlet"
dimension: 2
makespan: 12.5
robots:
  - name: "A"
    waypoints:  # [t, x, y, yaw]
      - [0, -6, 1.25, 0]
      - [6, 0, 1.25, 0]
      - [7, 0, 0.5, 0]
      - [12.5, 6, 1.25, 0]
  - name: "B"
    waypoints:  # [t, x, y, yaw]
      - [0, 6, 1.25, 0]
      - [12.5, -6, 1.25, 0]
