# Beyond the paper: a doorway bottleneck with a person coming through from
# the other side.
#
# Not in the paper; a standard social-navigation case: the 1.2 m doorway
# takes one of the robot and the person at a time, and both reach it at
# about the same time, so one has to wait.  Start and goal 7 m apart.
#
# Geometry (metres):
#   hall, walls on the rectangle x in [-2.5, 9.5], y in [-4, 4], split into
#   two rooms by a 0.2 m thick wall at x = 2.5 (x in [2.4, 2.6]) with a
#   1.2 m doorway, y in [-0.6, 0.6], holding the open door "doorway" (an
#   experiment can close it with Simulator::SetDoorOpen).
#   robot: start (0, 0) facing +x, at rest, 2.4 m before the wall; goal
#   (7, 0) in the other room; straight line along y = 0 through the
#   doorway's centre.
#   person 1: from (8.5, 0) in the far room, through the doorway, to
#   (-1.5, 0) at 1.1 m/s; reaches the doorway after ~5.5 s, when a 0.5 m/s
#   robot is there too.
#
# Robot: max 1.0 m/s, 0.5 rad/s (the paper's limits), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The person reacts to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 8
world:
  walls:
    - {points: [[-2.5, -4], [9.5, -4], [9.5, 4], [-2.5, 4]], closed: true}
  boxes:
    - {min: [2.4, -4], max: [2.6, -0.6]}
    - {min: [2.4, 0.6], max: [2.6, 4]}
  doors:
    - {name: doorway, a: [2.5, -0.6], b: [2.5, 0.6], open: true}
robot:
  start: [0, 0, 0]
  goal: [7.0, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [8.5, 0.0], goal: [-1.5, 0.0], desired_speed: 1.1}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
