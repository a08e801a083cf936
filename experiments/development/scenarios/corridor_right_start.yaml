# DIAGNOSTIC, not a paper scenario and in no table: experiments/scenarios/
# corridor.yaml with the robot's start and goal moved 0.35 m to its right
# (y = -0.35, as far right as teb's min_obstacle_dist 0.5 lets the band be),
# so that the robot is on its side of the corridor before the person comes.
# It asks whether the corridor can be passed at all once the robot is there
# (paper/README.md, "Why" point 2; experiments/development/
# corridor_right_start.yaml).  Everything else is corridor.yaml, whose
# comment follows.
#
# Scenario 3 of the paper: a narrow corridor with a door.
#
# Rebuilt from the text (the authors published no worlds): "(3) Scenario 3 -
# a mobile robot move around the door in the narrow corridor", Fig. 5
# ("Avoid door in corridor scenario") and "In Scenario 3, the robot was able
# to safely move away from the closed door".  The text does not say where
# the door is or whether the robot passes through it; here a door frame
# spans the corridor and its door is open (the door is named "door", so an
# experiment can close it with Simulator::SetDoorOpen, which blocks the
# corridor).  The paper also says that in corridors "it is necessary for the
# robot to follow human movement rules ... move closer to the curb on the
# right-of-way and avoid people coming from the opposite direction": a
# person comes the other way through the door.  Table 1 path lengths
# 6.9-7.8 m, so start and goal are 7.5 m apart.
#
# Geometry (metres):
#   corridor along x, 2.2 m wide (inner wall faces y = -1.1 and y = 1.1),
#   closed at x = -1.5 and x = 10.5.  A robot (0.4 m wide) and a person
#   (0.6 m wide) pass each other with ~1.2 m to spare.
#   door frame at x = 5.5: two 0.2 m thick jambs (x in [5.4, 5.6]) from the
#   walls to y = -0.6 and y = 0.6, leaving a 1.2 m opening (centred on
#   y = 0) with the open door "door" in it.  Only one of the robot and the
#   person fits through at a time.
#   robot: start (0, 0) facing +x, at rest; goal (7.5, 0), 2 m beyond the
#   door; straight line along the corridor's centre (y = 0).
#   person 1: from (9.5, 0.3) to (-1.0, 0.3) at 1.0 m/s, 0.3 m left of the
#   robot's line (the person's right-hand side); goes through the door at
#   ~4 s (a 0.5 m/s robot is then at x ~1.75) and meets the robot in the
#   corridor after ~6.5 s near x = 3.0, before the robot reaches the door.
#
# Robot: the paper's limits (max 1.0 m/s, 0.5 rad/s), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The person reacts to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 3
world:
  walls:
    - {points: [[-1.5, -1.1], [10.5, -1.1], [10.5, 1.1], [-1.5, 1.1]], closed: true}
  boxes:
    # Door jambs; the opening is y in [-0.6, 0.6].
    - {min: [5.4, -1.1], max: [5.6, -0.6]}
    - {min: [5.4, 0.6], max: [5.6, 1.1]}
  doors:
    - {name: door, a: [5.5, -0.6], b: [5.5, 0.6], open: true}
robot:
  start: [0, -0.35, 0]
  goal: [7.5, -0.35]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [9.5, 0.3], goal: [-1.0, 0.3], desired_speed: 1.0}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
