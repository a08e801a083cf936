# Scenario 4 of the paper: turn right at an intersection and avoid a person.
#
# Rebuilt from the text (the authors published no worlds): "(4) Scenario 4 -
# a robot turn right and avoid a person" and "In Scenario 4, the robot turns
# a wide angle at the intersection for the conventional TEB method, which
# risks causing a sudden collision with a human ... For the proposed MP-TEB
# method, the robot turns a smaller angle" (Fig. 6).  Table 1 path lengths
# 6.5-7.1 m; the straight start-goal distance here is 6.37 m, the corridor
# path about 8.5 m (the L's legs are 4.7 m and 4.3 m; shorter legs would put
# the start or the goal inside the intersection).
#
# Geometry (metres):
#   two 2.4 m wide corridors crossing (a "+" intersection): corridor A along
#   x (inner faces y = -1.2 and y = 1.2) from x = -1.5 to x = 8.0, corridor
#   B along y (inner faces x = 3.5 and x = 5.9, centre line x = 4.7) from
#   y = -8.2 to y = 4.0; all four ends closed.  The walls are one closed
#   outline with 0.1 m thickness, centred 0.05 m outside the faces.
#   robot: start (0, 0) facing +x (east), at rest, in corridor A; goal
#   (4.7, -4.3) in corridor B south of the intersection: drive east 4.7 m,
#   turn right (south), drive 4.3 m.  The straight start-goal line cuts the
#   inner corner (3.5, -1.2): the robot has to go round it.
#   person 1: comes north up corridor B on its right-hand side (x = 5.0),
#   from (5.0, -7.5), past the robot's goal, to (5.0, 0.3) in the
#   intersection, then turns left (west) into corridor A on its right-hand
#   side (y = 0.3) and walks to (-1.0, 0.3), at 1.0 m/s.  It reaches the
#   intersection at ~7.8 s and meets a 0.5 m/s robot (which reaches the
#   corner at ~10 s) at the intersection's entrance, x ~4, after ~8.6 s:
#   the person steps out of the branch the robot is about to turn into.
#
# Robot: the paper's limits (max 1.0 m/s, 0.5 rad/s), at rest at start,
# radius 0.2 m (sim default), goal tolerance 0.2 m (sim default).  LiDAR 8 m,
# camera HFOV 87 degrees.  The person reacts to the robot (default
# social_force.react_to_robot: true).  60 s timeout; the seed below is the
# default, the experiment tool sets simulation.seed per run.
simulation:
  duration: 60
  seed: 4
world:
  walls:
    - points: [[-1.55, 1.25], [3.45, 1.25], [3.45, 4.05], [5.95, 4.05],
               [5.95, 1.25], [8.05, 1.25], [8.05, -1.25], [5.95, -1.25],
               [5.95, -8.25], [3.45, -8.25], [3.45, -1.25], [-1.55, -1.25]]
      closed: true
      thickness: 0.1
robot:
  start: [0, 0, 0]
  goal: [4.7, -4.3]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
people:
  - {id: 1, start: [5.0, -7.5], waypoints: [[5.0, 0.3]], goal: [-1.0, 0.3],
     desired_speed: 1.0}
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
