# Bad input: odd team sizes for a family of swapping pairs.
# expect-key: family.robots.step
# expect-text: step must be even
family:
  type: warehouse
  robots:
    min: 2
    max: 8
    step: 1  # <- error
    default: 2
  robot: {geometry: {type: disc, radius: 0.15}}
