mpteb_add_test(cli_test SOURCES cli_test.cc DEPS)
target_compile_definitions(cli_test PRIVATE MPTEB_TOOL="$<TARGET_FILE:mpteb>")
add_dependencies(cli_test mpteb)

mpteb_add_test(scene_test SOURCES scene_test.cc DEPS mpteb::experiments_lib)

if(TARGET mpteb::sim)
  mpteb_add_test(scenarios_test SOURCES scenarios_test.cc DEPS mpteb::sim)
endif()
