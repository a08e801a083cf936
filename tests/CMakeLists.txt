include(GoogleTest)

# mpteb_add_test(<name> SOURCES ... DEPS ... [LABELS ...]): one gtest
# executable, each of its TESTs registered with ctest (with LABELS, e.g.
# `long`, so that `ctest -L long` finds them).
function(mpteb_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${MPTEB_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MPTEB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MPTEB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(properties "")
  if(ARG_LABELS)
    set(properties PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 900)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR} ${properties})
endfunction()

# The edge test kit every edge test links.
add_library(mpteb_edge_test_kit STATIC edge_test_kit.cc)
add_library(mpteb::edge_test_kit ALIAS mpteb_edge_test_kit)
target_compile_options(mpteb_edge_test_kit PRIVATE ${MPTEB_WARNINGS})
target_include_directories(mpteb_edge_test_kit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpteb_edge_test_kit PUBLIC mpteb::framework GTest::gtest)

foreach(folder framework agents edges predictors planners sim experiments)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt
     AND NOT folder IN_LIST MPTEB_SKIP_FOLDERS)
    add_subdirectory(${folder})
  endif()
endforeach()

# A downstream CMake project finds the installed mpteb (needs everything
# built, which ctest runs after).
add_test(NAME InstallAndFindPackage
         COMMAND ${CMAKE_COMMAND}
                 -DMPTEB_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DMPTEB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(InstallAndFindPackage PROPERTIES TIMEOUT 600)

# A one-node Slurm cluster runs the `mpteb experiment --slurm` script of a
# small grid as a 4-task array; the merge must equal the unsharded run
# (tests/slurm/slurm_array_test.sh; skipped when not root).
if(TARGET mpteb_episode)
  add_test(NAME SlurmArrayMergeEqualsUnsharded
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh
                   $<TARGET_FILE:mpteb> ${PROJECT_SOURCE_DIR})
  set_tests_properties(SlurmArrayMergeEqualsUnsharded PROPERTIES
                       LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900
                       RUN_SERIAL TRUE)
endif()
