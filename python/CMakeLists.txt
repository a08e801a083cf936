# The Python module `mpteb` (python/README.md): pybind11 bindings of the
# episode, experiment, simulator, planner, predictor and term APIs, built
# into build/python/ and installed into MPTEB_PYTHON_INSTALL_DIR.
#
# The interpreter is Debian's /usr/bin/python3 when it exists (its numpy,
# pytest and matplotlib are the Debian packages'); another one that comes
# first on PATH (e.g. pyenv's) has none of them.  Set Python3_EXECUTABLE to
# choose.
if(MPTEB_SANITIZE OR MPTEB_BUILD_FUZZERS)
  # The sanitizers' runtime must be loaded first, which a python3 process
  # loading the module does not do.
  message(STATUS "mpteb: Python module skipped (sanitizer build)")
  return()
endif()
if(NOT TARGET mpteb::episode)
  message(STATUS "mpteb: Python module skipped (no sim or predictors folder)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the bindings")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(NOT Python3_FOUND)
  message(STATUS "mpteb: Python module skipped (no Python 3 with its headers; "
                 "apt-get install python3-dev)")
  return()
endif()
# pybind11's own lookup (FindPythonLibsNew) takes this interpreter.
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE FILEPATH "" FORCE)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "mpteb: Python module skipped (pybind11 not found; "
                 "apt-get install pybind11-dev python3-pybind11)")
  return()
endif()
message(STATUS "mpteb: Python module for ${Python3_EXECUTABLE} "
               "(${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

pybind11_add_module(mpteb_python
  module.cc
  convert.cc
  episode_bindings.cc
  planner_bindings.cc
)
set_target_properties(mpteb_python PROPERTIES
  OUTPUT_NAME mpteb
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(mpteb_python PRIVATE ${MPTEB_WARNINGS})
target_include_directories(mpteb_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mpteb_python PRIVATE
  mpteb::episode mpteb::planners mpteb::terms mpteb::edges mpteb::predictors
  mpteb::sim mpteb::framework yaml-cpp)

set(MPTEB_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the module (relative: under the prefix)")
install(TARGETS mpteb_python LIBRARY DESTINATION ${MPTEB_PYTHON_INSTALL_DIR})

if(MPTEB_BUILD_TESTS)
  # pytest from the same interpreter; the tests compare with the tool.
  add_test(NAME PythonBindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(PythonBindings PROPERTIES
    LABELS python
    TIMEOUT 120
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPTEB_TOOL=$<TARGET_FILE:mpteb>;MPTEB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
