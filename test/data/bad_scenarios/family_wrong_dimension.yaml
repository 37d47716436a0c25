# Bad input: a family file whose dimension contradicts its type.
# expect-key: dimension
# expect-text: is 3D
dimension: 2  # <- error
family:
  type: maze_cross_3d
  robots: {min: 2, max: 8, default: 2}
  robot: {geometry: {type: sphere, radius: 0.15}}
