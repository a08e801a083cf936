mpteb_add_test(cli_test SOURCES cli_test.cc DEPS)
target_compile_definitions(cli_test PRIVATE MPTEB_TOOL="$<TARGET_FILE:mpteb>")
add_dependencies(cli_test mpteb)

mpteb_add_test(scene_test SOURCES scene_test.cc DEPS mpteb::planners)

if(TARGET mpteb::sim)
  mpteb_add_test(scenarios_test SOURCES scenarios_test.cc DEPS mpteb::sim)
endif()

if(TARGET mpteb::episode)
  mpteb_add_test(episode_test SOURCES episode_test.cc DEPS mpteb::episode)
endif()

if(TARGET mpteb::episode)
  mpteb_add_test(experiment_test SOURCES experiment_test.cc
                 DEPS mpteb::episode opencv_imgcodecs)
endif()

if(TARGET mpteb::episode)
  mpteb_add_test(params_files_test SOURCES params_files_test.cc
                 DEPS mpteb::episode mpteb::planners)
endif()

mpteb_add_test(params_command_test SOURCES params_command_test.cc DEPS)
target_compile_definitions(params_command_test PRIVATE
  MPTEB_TOOL="$<TARGET_FILE:mpteb>")
add_dependencies(params_command_test mpteb)

# 300 hteb episodes in one process (about a minute on 2 cores): the
# resident set stays bounded.  ctest -L long.
if(TARGET mpteb::episode)
  mpteb_add_test(long_run_test SOURCES long_run_test.cc DEPS mpteb::episode
                 LABELS long)
endif()

if(TARGET mpteb::episode)
  mpteb_add_test(sweep_test SOURCES sweep_test.cc DEPS mpteb::episode)
endif()

# `mpteb report` (experiments/report.h): the folder kinds, the data the
# pages carry, bad folders.
if(TARGET mpteb::report)
  mpteb_add_test(report_test SOURCES report_test.cc
                 DEPS mpteb::report mpteb::episode mpteb::predictors)
endif()

# The report in headless Chromium: no console errors, the slider moves the
# clock and the robot, a screenshot in build/report_browser/ (skipped, exit
# 77, without Chromium).
if(TARGET mpteb::report)
  add_test(NAME ReportInBrowser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh
                   $<TARGET_FILE:mpteb> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/report_browser)
  set_tests_properties(ReportInBrowser PROPERTIES
                       LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
