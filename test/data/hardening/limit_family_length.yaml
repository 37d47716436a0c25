# Limit (docs/scenarios.md, Limits): a robot spacing of 10 um.
# expect-key: family.parameters.robot_spacing
# expect-text: must be at least 0.001 m (family lengths are 1 mm .. 10 km)
family:
  type: track
  robots: {min: 2, max: 8, step: 2, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters: {robot_spacing: 0.00001}
