mpteb_add_test(edges_test
  SOURCES
    edge_shortest_path_test.cc
    edge_time_optimal_test.cc
  DEPS mpteb::edge_test_kit mpteb::edges mpteb::vertices mpteb::framework)
