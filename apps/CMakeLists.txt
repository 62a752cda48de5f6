add_executable(rpb main.cpp cli_options.cpp experiment_command.cpp output.cpp render_command.cpp run_command.cpp simulate.cpp)
target_compile_definitions(rpb PRIVATE RPB_VERSION="${PROJECT_VERSION}")
target_link_libraries(rpb PRIVATE rpb::render rpb::learning rpb::worlds CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
