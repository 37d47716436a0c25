# Bad input: a misspelt family parameter.
# expect-key: family.parameters.corridor_widht
# expect-text: unknown key 'corridor_widht'
family:
  type: track
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: disc, radius: 0.15}}
  parameters:
    corridor_widht: 0.5  # <- error
