# Bad input: a hallway wider than its bays.
# expect-key: family.parameters.hallway_width
# expect-text: must be less than the bay height
family:
  type: hallway_cross
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    hallway_width: 5.0  # <- error
