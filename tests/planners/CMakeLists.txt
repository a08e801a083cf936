mpteb_add_test(planners_test
  SOURCES
    planner_request_test.cc
    teb_config_test.cc
    teb_planner_test.cc
    timed_elastic_band_test.cc
  DEPS mpteb::planners)

mpteb_add_test(dwa_test SOURCES dwa_planner_test.cc DEPS mpteb::planners)

mpteb_add_test(mpteb_test
  SOURCES
    give_way_test.cc
    meeting_point_test.cc
    mpteb_planner_test.cc
  DEPS mpteb::planners)

# hteb: the visibility graph, the class search and the planner.
mpteb_add_test(homotopy_test
  SOURCES
    homotopy_planner_test.cc
    initial_path_test.cc
    task_arena_pool_test.cc
    visibility_graph_test.cc
  DEPS mpteb::planners TBB::tbb)

# The crowd baselines (orca, sf).
mpteb_add_test(crowd_agent_test SOURCES crowd_agent_planner_test.cc DEPS mpteb::planners)

# Stepping out of the way of a person who would walk into the robot.
mpteb_add_test(evasion_test SOURCES evasion_test.cc DEPS mpteb::planners)

# Reasons for stops, turns on the spot and reverses.
mpteb_add_test(stop_reason_test SOURCES stop_reason_test.cc DEPS mpteb::planners)
