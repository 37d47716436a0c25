# Bad input: a zero family parameter.
# expect-key: family.parameters.aisle_width
# expect-text: must be positive
family:
  type: warehouse
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    aisle_width: 0  # <- error
