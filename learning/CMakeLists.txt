add_library(rpb_learning
  src/configuration.cpp
  src/coverage_set.cpp
  src/distance.cpp
  src/experiment.cpp
  src/experiment_records.cpp
  src/json_fields.cpp
  src/learner.cpp
  src/learner_interface.cpp
  src/offline.cpp
  src/ols.cpp
  src/parallel.cpp
  src/pareto.cpp
  src/model_gap.cpp
  src/planning.cpp
  src/preferences.cpp
  src/protocol.cpp
  src/q_table.cpp
  src/rfpb.cpp
  src/robustness.cpp
  src/sql.cpp
  src/tlo.cpp
  src/world_batch.cpp)
rpb_module(rpb_learning learning)
# nlohmann_json is header-only: nothing of it is needed where the static library is linked.
target_link_libraries(rpb_learning PUBLIC rpb::worlds
                                   PRIVATE fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads)
