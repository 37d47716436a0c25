# Limit (docs/scenarios.md, Limits): each parameter within limits, the generated ring 12 km wide.
# expect-key: family
# expect-text: the generated workspace would be
family:
  type: track
  robots: {min: 2, max: 8, step: 2, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters: {corridor_width: 6000}
