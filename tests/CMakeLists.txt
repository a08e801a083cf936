include(GoogleTest)

# mpteb_add_test(<name> SOURCES ... DEPS ...): one gtest executable, each of its
# TESTs registered with ctest.
function(mpteb_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${MPTEB_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MPTEB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MPTEB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

# The edge test kit every edge test links.
add_library(mpteb_edge_test_kit STATIC edge_test_kit.cc)
add_library(mpteb::edge_test_kit ALIAS mpteb_edge_test_kit)
target_compile_options(mpteb_edge_test_kit PRIVATE ${MPTEB_WARNINGS})
target_include_directories(mpteb_edge_test_kit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpteb_edge_test_kit PUBLIC mpteb::framework GTest::gtest)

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
