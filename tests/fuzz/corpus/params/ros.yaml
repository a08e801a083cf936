TebLocalPlannerROS:
  max_vel_x: 0.5
  odom_topic: odom
  solver: dogleg
