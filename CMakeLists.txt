cmake_minimum_required(VERSION 3.18)
# C is enabled because PCL's CMake config pulls in VTK, whose MPI target needs it.
project(mpteb VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MPTEB_WITH_TORCH "Build the libtorch parts (Social GAN)" ON)
option(MPTEB_BUILD_TESTS "Build the tests" ON)
option(MPTEB_BUILD_BENCHMARKS "Build mpteb_bench" ON)
option(MPTEB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MPTEB_BUILD_FUZZERS "Build the libFuzzer targets (clang; make fuzz)" OFF)
option(MPTEB_WITH_PYTHON "Build the Python module mpteb (pybind11; python/)" ON)

if(MPTEB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen switches to its own aligned allocator under AddressSanitizer, which
  # does not match the system's libceres (built without it): matrices
  # allocated inside Ceres and freed in our inline code would be freed the
  # wrong way.  Keep glibc's aligned malloc, as the library does.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(MPTEB_BUILD_FUZZERS)
  # Everything instrumented for libFuzzer's coverage and AddressSanitizer;
  # the fuzz targets (tests/fuzz) link libFuzzer itself.  Eigen as under
  # MPTEB_SANITIZE.
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Every dependency is found here, once, so that imported targets are visible
# to every folder.
find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PCL REQUIRED COMPONENTS common kdtree search segmentation)
find_package(CGAL REQUIRED)
if(MPTEB_WITH_TORCH)
  find_package(Torch REQUIRED)
endif()
if(MPTEB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MPTEB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

set(MPTEB_WARNINGS -Wall -Wextra)

# mpteb_add_library(<folder> SOURCES ... DEPS ...) makes target mpteb_<folder>
# with alias mpteb::<folder>, installs it and its headers.
set(MPTEB_EXPORTED_TARGETS "" CACHE INTERNAL "")
function(mpteb_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mpteb_${name} ${ARG_SOURCES})
  add_library(mpteb::${name} ALIAS mpteb_${name})
  set_target_properties(mpteb_${name} PROPERTIES EXPORT_NAME ${name}
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_options(mpteb_${name} PRIVATE ${MPTEB_WARNINGS})
  target_include_directories(mpteb_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mpteb>)
  target_link_libraries(mpteb_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  install(TARGETS mpteb_${name} EXPORT mptebTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mpteb/${name})
endfunction()

if(MPTEB_BUILD_TESTS)
  enable_testing()
endif()

# Layers, lowest first: framework <- vertices <- edges <- terms <- planners;
# terms (the social cost terms as plug-ins) know no planner; agents
# (ORCA) stands on framework alone, below planners and sim, which may both
# use it; predictors and sim stand beside planners; experiments wires
# everything together.
# MPTEB_SKIP_FOLDERS leaves folders out (e.g. "sim;predictors"), for working
# on one layer while another is mid-change.
set(MPTEB_SKIP_FOLDERS "" CACHE STRING "Folders not to build")
foreach(folder framework agents vertices edges terms predictors planners sim experiments)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt
     AND NOT folder IN_LIST MPTEB_SKIP_FOLDERS)
    add_subdirectory(${folder})
  endif()
endforeach()
# The Python module (python/README.md) stands on the experiments layer.
if(MPTEB_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(MPTEB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MPTEB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

install(EXPORT mptebTargets NAMESPACE mpteb::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpteb)
configure_package_config_file(cmake/mptebConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mptebConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpteb)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mptebConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mptebConfig.cmake
              ${PROJECT_BINARY_DIR}/mptebConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpteb)
