# libFuzzer targets of the readers of user files (make fuzz; clang only).
# The libraries are built with -fsanitize=fuzzer-no-link,address (the root
# CMakeLists.txt); each target links libFuzzer's main.
add_custom_target(mpteb_fuzzers)
foreach(reader scenario params experiment model_file)
  add_executable(fuzz_${reader} fuzz_${reader}.cc)
  target_compile_definitions(fuzz_${reader} PRIVATE
    MPTEB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(fuzz_${reader} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  add_dependencies(mpteb_fuzzers fuzz_${reader})
endforeach()
target_link_libraries(fuzz_scenario PRIVATE mpteb::sim)
target_link_libraries(fuzz_params PRIVATE mpteb::planners)
target_link_libraries(fuzz_experiment PRIVATE mpteb::episode)
target_link_libraries(fuzz_model_file PRIVATE mpteb::predictors)
