# Bad input: a fractional count.
# expect-key: family.parameters.bay_rows
# expect-text: whole number
family:
  type: hallway_cross
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    bay_rows: 2.5  # <- error
