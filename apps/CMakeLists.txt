add_executable(rpb main.cpp simulate.cpp output.cpp)
target_compile_definitions(rpb PRIVATE RPB_VERSION="${PROJECT_VERSION}")
target_link_libraries(rpb PRIVATE rpb::worlds CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
