# libFuzzer targets, one per parser of outside input (RPB_FUZZ=ON; scripts/fuzz.sh builds and runs
# them). The libraries are instrumented by the project-wide flags; these link libFuzzer's main.
foreach(name map preferences coverage_set experiment_files)
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE rpb::learning rpb::worlds)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The command line's validators (apps/'s rpb_cli) and the scenario reader (rpb::runs).
add_executable(fuzz_cli_numbers cli_numbers_fuzzer.cpp)
target_link_libraries(fuzz_cli_numbers PRIVATE rpb_cli fmt::fmt)
target_link_options(fuzz_cli_numbers PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_scenario scenario_fuzzer.cpp)
target_link_libraries(fuzz_scenario PRIVATE rpb::runs fmt::fmt)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
