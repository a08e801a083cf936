# Scenario 1 of the paper: reverse direction (one person walking toward the
# robot, head-on).
#
# Rebuilt from the text (the authors published no worlds): "(1) Scenario 1 -
# a mobile robot and a person moving in the reverse direction" and Fig. 3
# ("Scenario 1: Reverse direction (a) simulation environment, ...").
# Table 1 path lengths 7.2-8.0 m, so start and goal are 7.5 m apart.
#
# Geometry (metres, world frame, x forward):
#   hall, walls on the rectangle x in [-2.5, 10.5], y in [-4, 4] (13 m x 8 m),
#   no other obstacles.
#   robot: start (0, 0) facing +x (theta 0), at rest; goal (7.5, 0);
#   straight line 7.5 m along y = 0.
#   person 1: starts at (9, 0) on the robot's line, 1.5 m beyond the goal,
#   walks at 1.0 m/s straight down the line to (-1.5, 0) (behind the robot's
#   start) and stops there.  Exactly head-on: the social force model breaks
#   the tie toward the person's right.
#   Timing: with the robot at ~0.5 m/s the two meet after ~6.2 s near
#   x = 2.8 (gap closing at 1.5 m/s).
#
# Robot: the paper's limits (max 1.0 m/s, 0.5 rad/s), starts at rest; radius
# 0.2 m (the sim's default; the paper gives none); other limits, wheel base
# and goal tolerance (0.2 m) are the sim's defaults.  LiDAR range 8 m, camera
# horizontal FOV 87 degrees (the paper).  The person reacts to the robot
# (react_to_robot left at the default social_force.react_to_robot: true).
# 60 s timeout.  simulation.seed is the default; the experiment tool sets
# it per run.
simulation:
  duration: 60
  seed: 1
world:
  walls:
    - {points: [[-2.5, -4], [10.5, -4], [10.5, 4], [-2.5, 4]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [7.5, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [9.0, 0.0], goal: [-1.5, 0.0], desired_speed: 1.0}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
