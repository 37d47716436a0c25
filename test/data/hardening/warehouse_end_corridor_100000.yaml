# Regression (issue 11): end_corridor_width 100000 hung cdr_plan past --time.
# expect-key: family.parameters.end_corridor_width
# expect-text: must be at most 10000 m
# Warehouse, 1 m aisles (CDR-RRT paper, Fig. 4e): N/2 parallel length-wise aisles of width 1 m
# between shelf blocks, one width-wise cross aisle through the middle, and open corridors above and
# below the shelves. The robot above aisle i and the robot below it swap. The number of aisles grows
# with N.
name: warehouse_1m
description: N/2 aisles of 1 m with a cross aisle; robots above and below each aisle swap.
goal_tolerance: 0.05
family:
  type: warehouse
  robots: {min: 2, max: 256, step: 2, default: 2}
  robot:
    geometry: {type: disc, radius: 0.15}
    max_speed: 1.0
  parameters:
    aisle_width: 1.0
    shelf_width: 1.0
    shelf_length: 4.0
    cross_aisle_width: 1.0
    end_corridor_width: 100000
