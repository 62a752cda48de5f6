# rpb::runs (docs/library.md): what a run is, below every front end. The world and run-set
# arguments as names (WorldArgs, RunArgs) and the one function each that turns them into checked
# WorldOptions and RunConfigs, the limits on what a run may ask for, the scenario-file reader, and
# the experiment engine with the output folders it writes.
# The command line (apps/), the Python package (python/) and the fuzzers (fuzz/) use it; its
# headers hold JSON values (the scenario's contents, what outputs record), so nlohmann_json is a
# public dependency of this component alone.
add_library(rpb_runs STATIC src/experiment_engine.cpp src/limits.cpp src/output.cpp src/run_config.cpp src/scenario.cpp
                            src/world_args.cpp)
target_compile_definitions(rpb_runs PRIVATE RPB_VERSION="${PROJECT_VERSION}")
rpb_module(rpb_runs runs)
target_link_libraries(rpb_runs PUBLIC rpb::learning rpb::worlds nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
