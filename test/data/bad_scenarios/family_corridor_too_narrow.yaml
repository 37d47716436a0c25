# Bad input: a ring corridor narrower than the robots.
# expect-key: family
# expect-text: less than the robot's bounding radius
family:  # <- error
  type: track
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    corridor_width: 0.25
