# The paper's scenario 3: a narrow corridor with a door.  The robot drives
# along a 2 m wide corridor through an open door while a person walks the
# other way.  Units: metres, seconds, radians unless a key says degrees.
simulation:
  dt: 0.05
  control_period: 0.1
  duration: 40
  seed: 3
world:
  wall_height: 2.5
  walls:
    - {points: [[-1, -1], [11, -1]], thickness: 0.1}
    - {points: [[-1, 1], [11, 1]], thickness: 0.1}
  segments:
    # Door frame at x = 5: the opening is y in [-0.5, 0.5].
    - {a: [5, -1], b: [5, -0.5]}
    - {a: [5, 0.5], b: [5, 1]}
  doors:
    - {name: middle, a: [5, -0.5], b: [5, 0.5], open: true}
robot:
  start: [0, 0, 0]
  goal: [9.5, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
people:
  - id: 1
    start: [9.5, 0.2]
    goal: [0.0, 0.2]
    desired_speed: 1.0
perception:
  mode: simulated
  detector: fusion
