# Beyond the paper: overtaking a slower person walking the same way.
#
# Not in the paper; a standard social-navigation case.  A robot that only
# follows the person reaches the goal late (the person walks at 0.5 m/s
# past the goal); a social robot overtakes on the person's left (the
# person keeps slightly right).
#
# Geometry (metres):
#   corridor along x, 3 m wide (walls y = -1.5 and y = 1.5), closed at
#   x = -1.5 and x = 12.
#   robot: start (0, 0) facing +x, at rest; goal (8, 0); straight line
#   along y = 0.
#   person 1: 2 m ahead of the robot and 0.2 m to its right, walking the
#   same way: from (2, -0.2) to (11, -0.2) at 0.5 m/s, then stands.  It
#   passes the robot's goal at x = 8 after 12 s.  A robot at 1.0 m/s
#   catches up (surface gap 1.5 m closing at 0.5 m/s) near x = 5 after
#   ~6 s; a robot at 0.5 m/s or less never passes it.
#
# Robot: max 1.0 m/s, 0.5 rad/s (the paper's limits), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The person reacts to the robot (default
# social_force.react_to_robot: true; a robot behind is outside the 200
# degree field of view and weighted 0.5).  60 s timeout; the seed below is
# the default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 6
world:
  walls:
    - {points: [[-1.5, -1.5], [12, -1.5], [12, 1.5], [-1.5, 1.5]], closed: true}
robot:
  start: [0, 0, 0]
  goal: [8.0, 0]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [2.0, -0.2], goal: [11.0, -0.2], desired_speed: 0.5}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
