mpteb_add_test(planners_test
  SOURCES
    planner_request_test.cc
    teb_config_test.cc
    teb_planner_test.cc
    timed_elastic_band_test.cc
  DEPS mpteb::experiments_lib mpteb::planners)
