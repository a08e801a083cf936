mpteb_add_test(agents_test
  SOURCES
    orca_test.cc
  DEPS
    mpteb::agents
)
