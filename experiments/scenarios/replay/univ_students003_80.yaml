# Replay of univ (students003), recording time 80-120 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 8 m from (8.24, 3.65) to (9.3, 11.58), at right angles to
# the recording's dominant walking axis (-7.6 deg), through the median
# (8.77, 7.61) of the moving people's positions, inside the
# recording's extent x [-0.17, 15.44], y [-0.22, 13.85] less 0.5 m (recording frame,
# offset 0).
# Window figures: 55 people cross the robot's line within the window,
# 121 people present in it (41 at its start); nearest person
# 2.57 m from the start at the window's start, 2.07 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: univ, recording: students003, start_s: 80, duration_s: 40}
robot:
  start: [8.24, 3.65, 1.4379]
  goal: [9.3, 11.58]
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
