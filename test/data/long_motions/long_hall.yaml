# Long motions (issue 11): a 10 km open hall, 16 box robots from one end to the other. One iteration of
# a stock OMPL planner here checks kilometres of motion; test/tools/CMakeLists.txt runs every planner on it.
name: long_hall
dimension: 2
bounds: {min: [-5000.0, -10.0], max: [5000.0, 10.0]}
robots:
  - name: R0
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -9.0, 0.0]
    goal: [4990.0, 9.0, 0.0]
  - name: R1
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -7.8, 0.0]
    goal: [4990.0, 7.8, 0.0]
  - name: R2
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -6.6, 0.0]
    goal: [4990.0, 6.6, 0.0]
  - name: R3
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -5.4, 0.0]
    goal: [4990.0, 5.4, 0.0]
  - name: R4
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -4.2, 0.0]
    goal: [4990.0, 4.2, 0.0]
  - name: R5
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -3.0, 0.0]
    goal: [4990.0, 3.0, 0.0]
  - name: R6
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -1.8, 0.0]
    goal: [4990.0, 1.8, 0.0]
  - name: R7
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, -0.6, 0.0]
    goal: [4990.0, 0.6, 0.0]
  - name: R8
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 0.6, 0.0]
    goal: [4990.0, -0.6, 0.0]
  - name: R9
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 1.8, 0.0]
    goal: [4990.0, -1.8, 0.0]
  - name: R10
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 3.0, 0.0]
    goal: [4990.0, -3.0, 0.0]
  - name: R11
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 4.2, 0.0]
    goal: [4990.0, -4.2, 0.0]
  - name: R12
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 5.4, 0.0]
    goal: [4990.0, -5.4, 0.0]
  - name: R13
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 6.6, 0.0]
    goal: [4990.0, -6.6, 0.0]
  - name: R14
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 7.8, 0.0]
    goal: [4990.0, -7.8, 0.0]
  - name: R15
    geometry: {type: box, size: [0.5, 0.3]}
    start: [-4990.0, 9.0, 0.0]
    goal: [4990.0, -9.0, 0.0]
