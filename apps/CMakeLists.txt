# The command line's shared pieces (the world options and the run-set arguments, with their
# one-line messages, and the limits; no CLI11) are a library of their own: the rpb executable and the Python package
# (python/) turn their arguments into worlds and run configs through the same code.
add_library(rpb_app_options STATIC run_config.cpp world_args.cpp)
target_include_directories(rpb_app_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpb_app_options PUBLIC rpb::learning rpb::worlds nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

add_executable(rpb main.cpp bench_command.cpp cli_options.cpp experiment_command.cpp golden_command.cpp modelgap_command.cpp output.cpp output_record.cpp pareto_command.cpp
                   render_command.cpp run_command.cpp scenario.cpp simulate_command.cpp worlds_command.cpp)
target_compile_definitions(rpb PRIVATE RPB_VERSION="${PROJECT_VERSION}")
target_link_libraries(rpb PRIVATE rpb_app_options rpb::render rpb::learning rpb::worlds CLI11::CLI11 nlohmann_json::nlohmann_json
                                  fmt::fmt Threads::Threads)
if(RPB_INSTALL)
  install(TARGETS rpb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
