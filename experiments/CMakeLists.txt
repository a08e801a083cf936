# Pieces of the experiments layer that the tool, tests and benchmarks share.
# plan.png (`mpteb plan`), drawn with the simulator's figures
# (sim/figure.h); a build without sim/ plans and writes trajectory.csv only.
if(TARGET mpteb::sim)
  add_library(mpteb_experiments_lib plan_render.cc)
  add_library(mpteb::experiments_lib ALIAS mpteb_experiments_lib)
  target_compile_options(mpteb_experiments_lib PRIVATE ${MPTEB_WARNINGS})
  target_include_directories(mpteb_experiments_lib PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mpteb_experiments_lib
    PUBLIC mpteb::planners mpteb::edges mpteb::vertices mpteb::framework
    PRIVATE mpteb::sim opencv_core opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(mpteb_experiments_lib PUBLIC MPTEB_HAVE_PLAN_RENDER)
endif()

# One closed-loop episode (episode.h): simulator, predictors and planners
# wired together, for `mpteb run`, `mpteb experiment` and the tests.
if(TARGET mpteb::sim AND TARGET mpteb::predictors)
  # experiment.cc and table1.cc: grids of episodes (`mpteb experiment`,
  # `mpteb merge`, `mpteb table`).
  # Installed and exported (mpteb::episode, experiments/episode.h), so that a
  # program outside the tree runs episodes with its own terms.
  add_library(mpteb_episode episode.cc experiment.cc table1.cc)
  add_library(mpteb::episode ALIAS mpteb_episode)
  set_target_properties(mpteb_episode PROPERTIES EXPORT_NAME episode
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_options(mpteb_episode PRIVATE ${MPTEB_WARNINGS})
  target_compile_definitions(mpteb_episode PRIVATE
    MPTEB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(mpteb_episode PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mpteb>)
  target_link_libraries(mpteb_episode
    PUBLIC mpteb::planners mpteb::sim mpteb::predictors mpteb::framework
           yaml-cpp
    PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
  install(TARGETS mpteb_episode EXPORT mptebTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES episode.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mpteb/experiments)
endif()

# `mpteb report DIR` (report.h): the browser viewer, its HTML, JS and CSS
# templates (experiments/report/) embedded into the library at build time.
if(TARGET mpteb::episode)
  set(MPTEB_REPORT_TEMPLATES
    ${CMAKE_CURRENT_SOURCE_DIR}/report/index.html
    ${CMAKE_CURRENT_SOURCE_DIR}/report/player.html
    ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.js
    ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.css)
  set(MPTEB_REPORT_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
  add_custom_command(
    OUTPUT ${MPTEB_REPORT_ASSETS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${MPTEB_REPORT_ASSETS}
            "-DFILES=${MPTEB_REPORT_TEMPLATES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${MPTEB_REPORT_TEMPLATES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding the report viewer's templates"
    VERBATIM)
  add_library(mpteb_report STATIC report.cc ${MPTEB_REPORT_ASSETS})
  add_library(mpteb::report ALIAS mpteb_report)
  target_compile_options(mpteb_report PRIVATE ${MPTEB_WARNINGS})
  target_include_directories(mpteb_report PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mpteb_report
    PUBLIC mpteb::framework
    PRIVATE mpteb::episode mpteb::predictors)
endif()

# The tool and the benchmarks link every layer that is built.
set(MPTEB_ALL_LIBS "")
foreach(lib report episode experiments_lib planners terms sim predictors edges vertices agents framework)
  if(TARGET mpteb::${lib})
    list(APPEND MPTEB_ALL_LIBS mpteb::${lib})
  endif()
endforeach()

add_executable(mpteb
  mpteb_main.cc
  params_command.cc
  plan_command.cc
  predict_command.cc
)
if(TARGET mpteb::episode)
  target_sources(mpteb PRIVATE experiment_command.cc report_command.cc
                               run_command.cc)
else()
  # A build without the simulator or the predictors has no closed loop.
  target_sources(mpteb PRIVATE pending_commands.cc)
endif()
target_compile_options(mpteb PRIVATE ${MPTEB_WARNINGS})
target_include_directories(mpteb PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mpteb PRIVATE ${MPTEB_ALL_LIBS} CLI11::CLI11)
install(TARGETS mpteb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(MPTEB_BUILD_BENCHMARKS)
  # Every bench_*.cc in experiments/bench/ adds cases to mpteb_bench.
  file(GLOB MPTEB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cc)
  add_executable(mpteb_bench ${MPTEB_BENCH_SOURCES})
  target_compile_options(mpteb_bench PRIVATE ${MPTEB_WARNINGS})
  target_include_directories(mpteb_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(mpteb_bench PRIVATE ${MPTEB_ALL_LIBS} benchmark::benchmark_main)
endif()

# Preview PNGs of the sim scenarios (experiments/scenarios/README.md).
if(TARGET mpteb::sim)
  add_executable(mpteb_scenario_preview scenario_preview.cc)
  target_compile_options(mpteb_scenario_preview PRIVATE ${MPTEB_WARNINGS})
  target_link_libraries(mpteb_scenario_preview PRIVATE mpteb::sim opencv_imgproc)
endif()
