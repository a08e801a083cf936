# Replay of hotel (biwi_hotel), recording time 420-460 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 6.6 m from (-2.75, -2.85) to (3.85, -2.72), at right angles to
# the recording's dominant walking axis (-88.9 deg), through the median
# (1.99, -2.76) of the moving people's positions, inside the
# recording's extent x [-3.25, 4.35], y [-10.31, 4.31] less 0.5 m (recording frame,
# offset 0).
# Window figures: 19 people cross the robot's line within the window,
# 34 people present in it (9 at its start); nearest person
# 4.26 m from the start at the window's start, 2.75 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: hotel, start_s: 420, duration_s: 40}
robot:
  start: [-2.75, -2.85, 0.0197]
  goal: [3.85, -2.72]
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
