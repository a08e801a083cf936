mpteb_add_test(agents_test
  SOURCES
    orca_test.cc
    social_force_test.cc
  DEPS
    mpteb::agents
)
