# Replay of zara1 (crowds_zara01), recording time 250-290 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 8 m from (6.99, 0.71) to (7.32, 8.7), at right angles to
# the recording's dominant walking axis (-2.4 deg), through the median
# (7.15, 4.71) of the moving people's positions, inside the
# recording's extent x [-0.14, 15.48], y [-0.37, 12.39] less 0.5 m (recording frame,
# offset 0).
# Window figures: 21 people cross the robot's line within the window,
# 23 people present in it (4 at its start); nearest person
# 2.85 m from the start at the window's start, 6.77 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: zara1, start_s: 250, duration_s: 40}
robot:
  start: [6.99, 0.71, 1.5295]
  goal: [7.32, 8.7]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
  max_acc: 0.5
  max_acc_omega: 0.5
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
