# Bad input: family parameters that make the generated robots overlap (spacing below a diameter).
# expect-key: family
# expect-text: overlaps the start of robots[0] 'top_0'
family:  # <- error
  type: track
  robots: {min: 2, max: 8, default: 4}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    robot_spacing: 0.2
