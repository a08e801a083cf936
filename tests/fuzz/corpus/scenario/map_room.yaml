# A scenario on an occupancy-grid map (map.yaml beside this file): the robot
# crosses the room past the pillar while a person walks around it.
simulation:
  duration: 15
  seed: 5
world:
  map: map.yaml
  map_conversion: contours
robot:
  start: [-1.3, -0.5, 0]
  goal: [1.3, -0.5]
people:
  - {id: 1, start: [1.3, 0.8], goal: [-1.3, 0.8], desired_speed: 0.8}
perception:
  mode: ground_truth
