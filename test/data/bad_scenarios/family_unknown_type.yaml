# Bad input: an unknown family type.
# expect-key: family.type
# expect-text: unknown family type
family:
  type: racetrack  # <- error
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
