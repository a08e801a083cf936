# A ROS map_server map: a 4 m x 3 m room (10 cm cells) with a pillar.
image: map.pgm
resolution: 0.1
origin: [-2.0, -1.5, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
