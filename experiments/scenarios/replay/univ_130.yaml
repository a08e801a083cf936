# Replay of univ (students001), recording time 130-170 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 8 m from (7.58, 2.78) to (7.84, 10.78), at right angles to
# the recording's dominant walking axis (-1.9 deg), through the median
# (7.71, 6.78) of the moving people's positions, inside the
# recording's extent x [-0.46, 15.47], y [-0.32, 13.89] less 0.5 m (recording frame,
# offset 0).
# Window figures: 41 people cross the robot's line within the window,
# 107 people present in it (43 at its start); nearest person
# 1.78 m from the start at the window's start, 1.22 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: univ, start_s: 130, duration_s: 40}
robot:
  start: [7.58, 2.78, 1.5383]
  goal: [7.84, 10.78]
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
