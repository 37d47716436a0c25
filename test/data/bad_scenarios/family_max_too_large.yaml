# Bad input: more robots than the 3D maze's bays hold.
# expect-key: family.robots.max
# expect-text: supports at most 18 robots
family:
  type: maze_cross_3d
  robots:
    min: 2
    max: 40  # <- error
    default: 2
  robot: {geometry: {type: sphere, radius: 0.15}}
