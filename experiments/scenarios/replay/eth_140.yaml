# Replay of eth (biwi_eth), recording time 140-180 s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: 7.99 m from (5.03, 9.33) to (5.66, 1.36), at right angles to
# the recording's dominant walking axis (4.5 deg), through the median
# (5.35, 5.34) of the moving people's positions, inside the
# recording's extent x [-7.69, 14.42], y [-3.17, 13.21] less 0.5 m (recording frame,
# offset 0).
# Window figures: 32 people cross the robot's line within the window,
# 42 people present in it (7 at its start); nearest person
# 2.54 m from the start at the window's start, 3.37 m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# 40 s (the default for a replay).
people:
  replay: {dataset: eth, start_s: 140, duration_s: 40}
robot:
  start: [5.03, 9.33, -1.4919]
  goal: [5.66, 1.36]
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
