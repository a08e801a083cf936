mpteb_add_test(edges_test
  SOURCES
    band_kinematics_test.cc
    edge_acceleration_test.cc
    edge_dynamic_obstacle_test.cc
    edge_inflated_obstacle_test.cc
    edge_kinematics_car_like_test.cc
    edge_kinematics_diff_drive_test.cc
    edge_obstacle_test.cc
    edge_prefer_rot_dir_test.cc
    edge_segment_obstacle_test.cc
    edge_shortest_path_test.cc
    edge_time_optimal_test.cc
    edge_velocity_test.cc
    edge_via_point_test.cc
    robot_footprint_test.cc
  DEPS mpteb::edge_test_kit mpteb::edges mpteb::vertices mpteb::framework)
