# One test file per term, the registry and the driver; on the terms layer
# alone (no planner).
mpteb_add_test(terms_test
  SOURCES
    term_human_like_test.cc
    term_personal_space_test.cc
    term_predicted_human_test.cc
    term_priority_side_test.cc
    term_registry_test.cc
  DEPS mpteb::terms mpteb::edges mpteb::vertices mpteb::framework)
