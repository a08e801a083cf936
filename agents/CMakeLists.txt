# Agent models shared by the simulator's people and the planners: ORCA and
# the social force model's interaction and slowing for bodies.
# Uses framework/ only (obstacle shapes).
mpteb_add_library(agents
  SOURCES
    orca.cc
    social_force.cc
  HEADERS
    orca.h
    social_force.h
  PUBLIC_DEPS
    mpteb::framework
    Eigen3::Eigen
)
