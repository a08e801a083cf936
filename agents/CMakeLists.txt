# Agent models shared by the simulator's people and the planners: ORCA.
# Uses framework/ only (obstacle shapes).
mpteb_add_library(agents
  SOURCES
    orca.cc
  HEADERS
    orca.h
  PUBLIC_DEPS
    mpteb::framework
    Eigen3::Eigen
)
