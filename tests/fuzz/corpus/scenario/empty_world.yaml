# An empty hall, no people: the robot drives 4 m to its goal.
simulation:
  duration: 20
  seed: 1
world:
  walls:
    - {points: [[-2, -3], [7, -3], [7, 3], [-2, 3]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [4, 0]
  max_v: 1.0
lidar:
  enabled: false
camera:
  enabled: false
perception:
  mode: ground_truth
