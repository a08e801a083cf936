mpteb_add_test(framework_test
  SOURCES
    band_cholesky_test.cc
    band_structure_cache_test.cc
    edge_config_test.cc
    edge_evaluate_test.cc
    edge_registry_test.cc
    edge_test_kit_test.cc
    geometry_test.cc
    graph_test.cc
    optimizer_test.cc
    options_test.cc
    polyline_test.cc
    yaml_include_test.cc
    sparse_lm_test.cc
    vertex_test.cc
    yaml_util_test.cc
  DEPS mpteb::edge_test_kit mpteb::edges mpteb::vertices mpteb::framework)
