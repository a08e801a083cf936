# Replay of zara2 (crowds_zara02), recording time 370-410 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 8 m from (7.03, 1.97) to (7.36, 9.96), at right angles to
# the recording's dominant walking axis (-2.4 deg), through the median
# (7.19, 5.96) of the moving people's positions, inside the
# recording's extent x [-0.36, 15.56], y [-0.27, 13.94] less 0.5 m (recording frame,
# offset 0).
# Window figures: 19 people cross the robot's line within the window,
# 31 people present in it (11 at its start); nearest person
# 2.26 m from the start at the window's start, 2.99 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: zara2, start_s: 370, duration_s: 40}
robot:
  start: [7.03, 1.97, 1.5295]
  goal: [7.36, 9.96]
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
