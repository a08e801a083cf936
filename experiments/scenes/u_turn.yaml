# The goal lies behind the robot: turn around (or reverse, if allowed).
start: [0.0, 0.0, 0.0]
goal: [-3.0, 0.5, 3.14159]
robot:
  max_vel_x_backwards: 0.2
