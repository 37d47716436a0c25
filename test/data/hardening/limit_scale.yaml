# Limit (docs/scenarios.md, Limits): a 10 km corridor for 5 cm robots (ratio 2e5).
# expect-key: bounds
# expect-text: is more than 100000 times the smallest robot bounding radius
dimension: 2
bounds: {min: [-5000, 0], max: [5000, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.05}, start: [0.5, 0.5, 0], goal: [3, 3, 0]}
