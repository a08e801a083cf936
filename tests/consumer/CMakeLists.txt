# A downstream project: finds an installed mpteb and builds against it.
cmake_minimum_required(VERSION 3.18)
project(mpteb_consumer C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mpteb 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mpteb::planners mpteb::sim mpteb::predictors)
