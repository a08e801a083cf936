# MP-TEB with the no_cut_in_front term after eq. 8's three, on the paper's
# robot (1 m/s, 0.5 rad/s, a 0.2 m disc).  A zone of 3 s ahead of a walking
# person: crossing_90's robot, which passes about 2.5 m ahead of the person,
# is inside it.
max_vel_x: 1.0
max_vel_x_backwards: 0.2
max_vel_theta: 0.5
footprint_model: {type: circular, radius: 0.2}
mpteb:
  terms: [human_like, predicted_human, priority_side, no_cut_in_front]
  no_cut_in_front: {weight: 20, headway: 3, half_width: 0.5}
