# libFuzzer targets, one per parser of outside input (RPB_FUZZ=ON; scripts/fuzz.sh builds and runs
# them). The libraries are instrumented by the project-wide flags; these link libFuzzer's main.
foreach(name map preferences coverage_set experiment_files)
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE rpb::learning rpb::worlds)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The command line's validators live in the executable's sources: compile them in.
add_executable(fuzz_cli_numbers cli_numbers_fuzzer.cpp ${PROJECT_SOURCE_DIR}/apps/cli_options.cpp)
target_include_directories(fuzz_cli_numbers PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_cli_numbers PRIVATE rpb::worlds CLI11::CLI11 fmt::fmt)
target_link_options(fuzz_cli_numbers PRIVATE -fsanitize=fuzzer)
# The scenario reader lives in the executable's sources: compile it in.
add_executable(fuzz_scenario scenario_fuzzer.cpp ${PROJECT_SOURCE_DIR}/apps/scenario.cpp
                             ${PROJECT_SOURCE_DIR}/apps/world_args.cpp)
target_include_directories(fuzz_scenario PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_scenario PRIVATE rpb::learning rpb::worlds CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
