# Five people placed at random (population seed) in a 12 m x 10 m hall,
# walking between random waypoints; the benchmark's set-up.
simulation:
  duration: 30
  seed: 1
world:
  walls:
    - {points: [[-1, -5], [13, -5], [13, 5], [-1, 5]], closed: true, thickness: 0.1}
  boxes:
    - {min: [5, 1.5], max: [6, 2.5]}
robot:
  start: [0, 0, 0]
  goal: [12, 0]
crowd:
  count: 5
  area: [1, -4, 12, 4]
  waypoints: 3
  at_end: loop
perception:
  detector: fusion
