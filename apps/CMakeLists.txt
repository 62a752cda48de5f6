# The command line: CLI11's definitions of every subcommand, their mapping to the run description
# (rpb::runs, runs/), and the printing of results. Its validators (cli_options.cpp) are a small
# library of their own, which the command-line fuzzer also links (fuzz/); nothing outside apps/
# names a source of this folder (tests/layering_test.sh).
add_library(rpb_cli STATIC cli_options.cpp scenario_options.cpp)
target_include_directories(rpb_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpb_cli PUBLIC rpb::runs CLI11::CLI11 PRIVATE fmt::fmt)
if(RPB_FUZZ)
  return()
endif()

add_executable(rpb main.cpp bench_command.cpp experiment_command.cpp golden_command.cpp modelgap_command.cpp output_record.cpp pareto_command.cpp
                   render_command.cpp run_command.cpp simulate_command.cpp worlds_command.cpp)
target_compile_definitions(rpb PRIVATE RPB_VERSION="${PROJECT_VERSION}")
target_link_libraries(rpb PRIVATE rpb_cli rpb::runs rpb::render rpb::learning rpb::worlds CLI11::CLI11 nlohmann_json::nlohmann_json
                                  fmt::fmt Threads::Threads)
if(RPB_INSTALL)
  install(TARGETS rpb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
