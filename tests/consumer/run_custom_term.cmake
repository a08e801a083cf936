# ctest driver for examples/custom_term: installs the built project into a
# scratch prefix, configures and builds the example against it, runs its
# test and its program with the term switched on and off.
foreach(var MPTEB_BINARY_DIR MPTEB_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(example ${MPTEB_SOURCE_DIR}/examples/custom_term)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${MPTEB_BINARY_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${example} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/no_cut_in_front_test
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "PASSED")
  message(FATAL_ERROR "the example's test failed: ${rc}\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/custom_term_episode
                        ${MPTEB_SOURCE_DIR}/experiments/scenarios/crossing_90.yaml
                        ${example}/term_on.yaml ${example}/term_off.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example's program failed: ${rc}\n${err}")
endif()
# On: the term's edges were in the bands of some planning calls, with a
# cost (the robot was in a zone); off: in none.
if(NOT out MATCHES "term_on.yaml: no_cut_in_front edges [1-9][0-9]* in [1-9][0-9]* of [0-9]+ planning calls, cost [0-9]*[.]?[0-9]*[1-9][0-9.e+-]*; success 1"
   OR NOT out MATCHES "term_off.yaml: no_cut_in_front edges 0 in 0 of [1-9][0-9]* planning calls, cost 0; success 1")
  message(FATAL_ERROR "the term was not switched on and off from YAML")
endif()
