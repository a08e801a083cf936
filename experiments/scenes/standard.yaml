# The benchmark scene of BM_TebStandardScene: 10 m straight ahead past five
# staggered point obstacles, point footprint, teb defaults.
start: [0.0, 0.0, 0.0]
goal: [10.0, 0.0, 0.0]
obstacles:
  - {type: point, position: [2.0, 0.2]}
  - {type: point, position: [3.5, -0.2]}
  - {type: point, position: [5.0, 0.2]}
  - {type: point, position: [6.5, -0.2]}
  - {type: point, position: [8.0, 0.2]}
