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

# The edge test kit every edge test links; installed and exported
# (mpteb::edge_test_kit, header tests/edge_test_kit.h) so that edges and
# terms written outside the tree are tested the same way.
add_library(mpteb_edge_test_kit STATIC edge_test_kit.cc)
add_library(mpteb::edge_test_kit ALIAS mpteb_edge_test_kit)
set_target_properties(mpteb_edge_test_kit PROPERTIES EXPORT_NAME edge_test_kit
                      POSITION_INDEPENDENT_CODE ON)
target_compile_options(mpteb_edge_test_kit PRIVATE ${MPTEB_WARNINGS})
target_include_directories(mpteb_edge_test_kit PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mpteb>)
target_link_libraries(mpteb_edge_test_kit PUBLIC mpteb::framework GTest::gtest)
install(TARGETS mpteb_edge_test_kit EXPORT mptebTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES edge_test_kit.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mpteb/tests)

# terms/README.md's tutorial code against the files it quotes.
mpteb_add_test(readme_snippets_test SOURCES readme_snippets_test.cc)

# No tracked text file speaks of the workplace: its working periods, its
# tracker numbers or the machine's paths (skipped outside a git checkout).
add_test(NAME NoWorkplaceWords
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workplace_words_test.sh
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(NoWorkplaceWords PROPERTIES SKIP_RETURN_CODE 77)

foreach(folder framework agents edges terms predictors planners sim experiments)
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

# examples/custom_term, a project with a cost term of its own, built against
# the installed tree: its test (the edge test kit) passes and its program
# runs an episode with the term switched on and off from YAML.
if(TARGET mpteb::episode)
  add_test(NAME CustomTermExample
           COMMAND ${CMAKE_COMMAND}
                   -DMPTEB_BINARY_DIR=${PROJECT_BINARY_DIR}
                   -DMPTEB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/custom_term_check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_custom_term.cmake)
  set_tests_properties(CustomTermExample PROPERTIES TIMEOUT 900)
endif()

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
