# Every obstacle shape, a polygon footprint and a moving obstacle crossing
# the way (constant velocity, EdgeDynamicObstacle).
start: [0.0, 0.0, 0.0]
goal: [8.0, 1.0, 0.0]
robot:
  max_vel_x: 0.5
  max_vel_theta: 0.5
  footprint_model:
    type: polygon
    vertices: [[-0.2, -0.15], [0.25, -0.15], [0.25, 0.15], [-0.2, 0.15]]
obstacles:
  - {type: circle, position: [2.0, 0.6], radius: 0.3}
  - {type: polygon, vertices: [[3.6, -1.2], [4.4, -1.2], [4.0, -0.3]]}
  - {type: segment, from: [5.5, 1.6], to: [6.2, 2.4]}
  - {type: point, position: [6.0, -3.0], velocity: [0.0, 0.35]}
