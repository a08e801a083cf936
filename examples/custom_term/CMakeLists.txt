# A project outside the mpteb tree: a cost term of its own, tested with
# mpteb's edge test kit and switched on and off from YAML in a closed-loop
# episode, all against an installed mpteb (find_package).
cmake_minimum_required(VERSION 3.18)
# C: PCL's config, pulled in by mpteb's, needs it.
project(mpteb_custom_term C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mpteb 0.1 REQUIRED)
enable_testing()

# The term's test: the edge with the kit, the term on a band, its YAML.
add_executable(no_cut_in_front_test no_cut_in_front_test.cc)
target_link_libraries(no_cut_in_front_test PRIVATE
  mpteb::edge_test_kit mpteb::terms mpteb::planners GTest::gtest_main)
add_test(NAME no_cut_in_front_test COMMAND no_cut_in_front_test)

# One episode per parameter file: term_on.yaml, term_off.yaml.
add_executable(custom_term_episode main.cc)
target_link_libraries(custom_term_episode PRIVATE mpteb::episode)
