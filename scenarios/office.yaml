name: office
description: >-
  A 24 x 14 m office floor imported from a MovingAI map (maps/office.map, 1 m cells): six rooms with
  1 m doors off a 2 m corridor. The robots (the first agents of maps/office.scen) go from room to room.
map: {file: maps/office.map, cell_size: 1.0}
scen:
  file: maps/office.scen
  agents: 6
  geometry: {type: disc, radius: 0.3}
  max_speed: 1.0
