name: office_ros
description: >-
  The office floor of office.yaml as a ROS map_server map (maps/office_map.yaml: a PGM at 0.25 m per
  pixel, origin (-1, -1), a band of unknown cells around the building), with robots given in metres.
map: {file: maps/office_map.yaml}
robots:
  - {name: a, geometry: {type: disc, radius: 0.25}, start: [3.5, 10.5, 0.0], goal: [10.5, 3.5, 0.0]}
  - {name: b, geometry: {type: disc, radius: 0.25}, start: [10.5, 10.5, 0.0], goal: [3.5, 3.5, 0.0]}
  - {name: c, geometry: {type: disc, radius: 0.25}, start: [0.5, 7.5, 0.0], goal: [23.5, 6.5, 0.0]}
  - {name: d, geometry: {type: disc, radius: 0.25}, start: [23.5, 7.5, 0.0], goal: [0.5, 6.5, 0.0]}
