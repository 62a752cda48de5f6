// The arguments of a run set (`rpb run`, and `rpb.run` in Python) and the one function that turns
// them into a checked RunConfig: the configuration preset, every name parsed with the same
// one-line messages, the world built once to resolve the schedule, and the run set's size bounded.
#pragma once

#include <string>

#include "rpb/learning/protocol.h"
#include "rpb/learning/sql.h"
#include "rpb/runs/world_args.h"

namespace rpb {

/// What a run set is asked for, as given on the command line (names unparsed).
struct RunArgs {
  WorldArgs world;
  std::string config = "tuned";
  std::string init;  // empty: the configuration's
  std::string algo = "rpb";
  int runs = 1;
  int episodes_per_pref = 800;
  std::string prefs = "world";
  double phi = 0;  // 0: the paper's choice for the world
  std::string distance = "euclidean";
  std::string robustness = "stability";
  int window = 0;  // 0: min(50, episodes per preference)
  int eval_episodes = RunConfig{}.eval_episodes;
  SqlConfig sql;
  double gamma = -1;  // -1: the world's default
  std::uint64_t seed = 0;
  int jobs = 0;  // 0: all cores
  std::string out;
  bool force = false;
  std::string execution = "fixed";
  int tlo_thresholds = OfflineConfig{}.tlo_thresholds;
  int rfpb_regions = RfpbConfig{}.regions;
  double rfpb_membership = RfpbConfig{}.membership;
  double ols_weight_floor = OfflineConfig{}.ols_weight_floor;
  int max_offline_episodes = ConvergenceConfig{}.max_episodes;
  bool no_quality = false;
};

/// A run set's config with the world's spec it was checked against.
struct CheckedRun {
  RunConfig config;
  WorldSpec spec;
};

/// The RunConfig that `args` ask for, checked (run_config_problem, the run set's size). Throws
/// std::invalid_argument, or InputError for a bad map or schedule file.
CheckedRun checked_run_config(const RunArgs& args);

}  // namespace rpb
