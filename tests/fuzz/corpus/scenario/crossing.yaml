# Two people crossing in front of the robot in an open hall, one of them a
# scripted actor that ignores the robot; the LiDAR and the camera feed the
# fusion detector and the tracker.
simulation:
  duration: 20
  seed: 11
world:
  walls:
    - {points: [[-2, -6], [12, -6], [12, 6], [-2, 6]], closed: true}
  circles:
    - {center: [8, 3], radius: 0.3}
robot:
  start: [0, 0, 0]
  goal: [10, 0]
social_force:
  noise_std: 0.1
people:
  - {id: 1, start: [5, -4], goal: [5, 4], desired_speed: 1.2}
  - {id: 2, start: [7, 4], waypoints: [[7, -4], [3, -4]], at_end: loop,
     react_to_robot: false}
lidar:
  beams: 360
  range_max: 8.0
  noise_std: 0.01
camera:
  pose: [0.1, 0.0, 0.5, 0.0]
  hfov_deg: 87
  depth_noise: 0.001
perception:
  detector: fusion
  history_period: 0.4
  history_length: 8
  tracker:
    confirm_hits: 3
    max_coast_time: 1.0
