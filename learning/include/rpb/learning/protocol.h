// The paper's experiment protocol: runs, run sets, and the loss after a preference change.
//
// A run follows a schedule of preferences, `episodes_per_preference` learning episodes each, in
// one world, with one algorithm, from one seed. Per preference it records Gamma_c, the mean
// scalarized return of its last `window` episodes, and Gamma_l, the mean of its first `window`
// episodes; the loss of the change A -> B is Gamma_c(A) - Gamma_l(B), each under its own
// preference. Seeds: run i of a run set with base seed S uses seed derive_seed(S, i); within a
// run the world is seeded with derive_seed(seed, 0) and the learner's generator with
// derive_seed(seed, 1). Results never depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rpb/learning/learner.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Everything that defines a run except its seed.
struct RunConfig {
  WorldOptions world;
  Algorithm algorithm = Algorithm::kRpb;
  SqlConfig sql;
  RpbConfig rpb;
  OfflineConfig offline;
  RfpbConfig rfpb;
  std::vector<Vector> preferences;   ///< The schedule, in order.
  int episodes_per_preference = 800;
  int window = 50;                   ///< Episodes averaged for Gamma_c and Gamma_l.
  bool quality = true;               ///< Measure coverage-set quality against the exact CCS.
  int quality_episodes = 10;         ///< Evaluation episodes per stored policy.
  std::optional<Vector> hypervolume_reference;  ///< Default: the world's return_min.
};

/// The quality of a run's coverage set against the exact CCS of the run's final layout.
struct Quality {
  double hypervolume = 0;
  double true_hypervolume = 0;  ///< Of the exact CCS, with the same reference point.
  double expected_utility = 0;
  double true_expected_utility = 0;
  double max_utility_loss = 0;
  int cardinality = 0;
  int true_cardinality = 0;
};

/// Why a run config is invalid for a world, or empty.
std::string run_config_problem(const RunConfig& config, const WorldSpec& spec);

/// One learning episode of a run.
struct EpisodeRecord {
  int preference = 0;     ///< Index into the schedule.
  int steps = 0;
  bool terminated = false;
  double scalarized = 0;  ///< w . returns under the current preference.
  Vector returns;         ///< Undiscounted return per objective.
};

/// What one run produced.
struct RunResult {
  std::uint64_t seed = 0;
  std::vector<EpisodeRecord> episodes;
  std::vector<double> gamma_c;  ///< Per preference.
  std::vector<double> gamma_l;  ///< Per preference.
  std::vector<double> loss;     ///< Per change k = 1 .. P-1: gamma_c[k-1] - gamma_l[k].
  CoverageSet coverage;         ///< RPB's coverage set, or SQ-L's final policy.
  std::optional<Quality> quality;  ///< For algorithms that learn a coverage set.
};

/// Runs one run from `seed`.
RunResult run_once(const RunConfig& config, std::uint64_t seed);

/// Progress of a run set, reported from the calling thread.
struct Progress {
  int runs_done = 0;
  int runs = 0;
  std::int64_t episodes_done = 0;
  std::int64_t episodes = 0;
};

/// Runs `runs` runs (run i from derive_seed(base_seed, i)) on `jobs` threads; results in run
/// order. `on_progress`, when set, is called about twice a second and once at the end.
std::vector<RunResult> run_set(const RunConfig& config, int runs, std::uint64_t base_seed, int jobs,
                               const std::function<void(const Progress&)>& on_progress = {});

/// Mean and sample standard deviation (0 for fewer than two values).
struct Stat {
  double mean = 0;
  double sd = 0;
};

/// Mean and standard deviation over values.
Stat stat(const std::vector<double>& values);

/// The run set's figures over runs.
struct Summary {
  std::vector<Stat> gamma_c;  ///< Per preference, over runs.
  std::vector<Stat> gamma_l;  ///< Per preference, over runs.
  std::vector<Stat> loss;     ///< Per change, over runs.
  Stat mean_loss;             ///< Over runs, of each run's mean loss over its changes.
  std::optional<std::vector<Stat>> quality;  ///< Over runs, in the order of Quality's fields.
};

/// Whether an algorithm learns a coverage set (rather than one policy).
bool learns_coverage_set(Algorithm algorithm);

/// The names of Quality's fields, in order.
const std::vector<std::string>& quality_names();

/// Summarises a run set.
Summary summarize(const std::vector<RunResult>& runs);

}  // namespace rpb
