# A project of its own that reads a scenario through an installed rpb's run description (the
# ctest `consumer_runs`).
cmake_minimum_required(VERSION 3.22)
project(rpb_consumer_runs LANGUAGES CXX)
find_package(rpb 0.1 REQUIRED COMPONENTS runs)
add_executable(scenario_step main.cpp)
target_compile_definitions(scenario_step PRIVATE SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/dst-still.json")
target_link_libraries(scenario_step PRIVATE rpb::runs)
