# A wall across the way with a 0.9 m gap; a circular robot of radius 0.2 m
# fits through it.
start: [0.0, 0.0, 0.0]
goal: [6.0, 0.5, 0.0]
robot:
  footprint_model: {type: circular, radius: 0.2}
obstacles:
  - {type: segment, from: [3.0, -5.0], to: [3.0, 0.05]}
  - {type: segment, from: [3.0, 0.95], to: [3.0, 5.0]}
