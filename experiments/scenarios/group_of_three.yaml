# Beyond the paper: an oncoming group of three walking together.
#
# Not in the paper; a standard social-navigation case: the robot should go
# round the group, not through it.  Uses the sim's group feature (group: 1;
# cohesion pull social_force.group_strength toward the other members'
# centre when farther than (3 - 1) / 2 = 1 m).  Start and goal 7.5 m apart.
#
# Geometry (metres):
#   hall, walls on the rectangle x in [-2.5, 10.5], y in [-4, 4]; no other
#   obstacles.
#   robot: start (0, 0) facing +x, at rest; goal (7.5, 0); straight line
#   along y = 0.
#   group 1 (people 1-3): a V (the shape Moussaid et al. 2010 observed for
#   walking groups of three), centred on the robot's line, all at 1.0 m/s
#   toward the robot: person 1 from (9, 0.7) to (-1.5, 0.7), person 2 (the
#   middle, 0.5 m behind) from (9.5, 0) to (-1.5, 0), person 3 from
#   (9, -0.7) to (-1.5, -0.7).  The group is ~2 m wide; it meets a
#   0.5 m/s robot after ~6.2 s near x = 2.8.  (In this sim a group started
#   abreast does not stay abreast: the members fall into a file and swap
#   sides within ~4 s; the V keeps its two lanes.)
#
# Robot: max 1.0 m/s, 0.5 rad/s (the paper's limits), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The people react to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 7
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
  - {id: 1, start: [9.0, 0.7], goal: [-1.5, 0.7], desired_speed: 1.0, group: 1}
  - {id: 2, start: [9.5, 0.0], goal: [-1.5, 0.0], desired_speed: 1.0, group: 1}
  - {id: 3, start: [9.0, -0.7], goal: [-1.5, -0.7], desired_speed: 1.0, group: 1}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
