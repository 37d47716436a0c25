# Bad input: a default team size that is not in the family's range.
# expect-key: family.robots.default
# expect-text: must be one of the team sizes 2..8 step 2
family:
  type: track
  robots:
    min: 2
    max: 8
    default: 5  # <- error
  robot: {geometry: {type: disc, radius: 0.15}}
