// The paper's experiment protocol: runs, run sets, and the loss after a preference change.
//
// A run follows a schedule of preferences, `episodes_per_preference` learning episodes each, in
// one world, with one algorithm, from one seed. Per preference it records Gamma_c, the mean
// scalarized return of its last `window` episodes, and Gamma_l, the mean of its first `window`
// episodes; the loss of the change A -> B is Gamma_c(A) - Gamma_l(B), each under its own
// preference (the paper's online scoring). Beside it, the greedy scoring: `eval_episodes`
// episodes of the learner's current policy with epsilon 0 and no learning, in a copy of the world
// frozen at its current layout, at the start of each preference's block (the policy the change
// handed over) and at its end; the greedy loss of A -> B is end(A) - start(B). Seeds: run i of a
// run set with base seed S uses seed derive_seed(S, i); within a run each named stream (Stream)
// is derive_seed(seed, stream). Results never depend on the number of threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpb/learning/learner.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// The named random streams of a run: stream k is seeded with derive_seed(run seed, k).
enum Stream : std::uint64_t {
  kWorldStream = 0,     ///< The world (layouts, starts, outcomes), at the run's first reset.
  kLearnerStream = 1,   ///< The learner's exploration and tie-breaking.
  kOfflineStream = 2,   ///< OLS's and TLO's offline phase.
  kQualityStream = 3,   ///< The coverage-set quality evaluation.
  kInitStream = 4,      ///< Random initial values of the learner's tables.
  kEvalStream = 5,      ///< Greedy evaluations: derive_seed(derive_seed(seed, 5), 2 p + end).
  kScheduleStream = 6,  ///< A run's own random preference schedule (experiments that draw one per run).
};

/// The window the protocol uses when RunConfig::window is 0: min(50, episodes per preference).
inline constexpr int kDefaultWindow = 50;

/// Everything that defines a run except its seed.
struct RunConfig {
  WorldOptions world;
  Algorithm algorithm = Algorithm::kRpb;
  SqlConfig sql;
  RpbConfig rpb;
  OfflineConfig offline;
  RfpbConfig rfpb;
  std::vector<Vector> preferences;  ///< The schedule, in order.
  int episodes_per_preference = 800;
  int window = 0;             ///< Episodes averaged for Gamma_c and Gamma_l; 0: kDefaultWindow or fewer.
  int eval_episodes = 10;     ///< Greedy evaluation episodes at each block's start and end; 0: none.
  bool quality = true;        ///< Measure coverage-set quality against the exact CCS.
  int quality_episodes = 10;  ///< Evaluation episodes per stored policy.
  std::optional<Vector> hypervolume_reference;  ///< Default: the world's return_min.
  /// Accept an RPB or RFPB under which no change of the schedule hands over a policy: a control,
  /// a labelled data point of an experiment (docs/experiments.md), never the RPB of a comparison.
  bool control = false;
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
  bool operator==(const Quality&) const = default;
};

/// The window a config uses (its `window`, or min(kDefaultWindow, episodes per preference)).
int effective_window(const RunConfig& config);

/// The learner settings of a run config.
LearnerConfig learner_config(const RunConfig& config);

/// Why a run config is invalid for a world, or empty. An RPB or RFPB configuration under which no
/// change of the schedule bootstraps is invalid, unless it is a `control`: it would be SQ-L under
/// another name.
std::string run_config_problem(const RunConfig& config, const WorldSpec& spec);

/// One learning episode of a run.
struct EpisodeRecord {
  int preference = 0;  ///< Index into the schedule.
  int steps = 0;
  bool terminated = false;
  double scalarized = 0;  ///< w . returns under the current preference.
  Vector returns;         ///< Undiscounted return per objective.
  /// Per drift of the run's world (WorldOptions::drift, in order), the value its parameter had
  /// during the episode (drift_value); empty without drift.
  std::vector<double> drift;
};

/// What one run produced.
struct RunResult {
  std::uint64_t seed = 0;
  std::vector<EpisodeRecord> episodes;
  std::vector<double> gamma_c;       ///< Per preference.
  std::vector<double> gamma_l;       ///< Per preference.
  std::vector<double> loss;          ///< Per change k = 1 .. P-1: gamma_c[k-1] - gamma_l[k].
  std::vector<double> greedy_end;    ///< Per preference: greedy evaluation after its block (empty: none).
  std::vector<double> greedy_start;  ///< Per preference: greedy evaluation before its block.
  std::vector<double> greedy_loss;   ///< Per change k: greedy_end[k-1] - greedy_start[k].
  std::vector<int> bootstrapped;     ///< Per change k: 1 when the learner bootstrapped there.
  CoverageSet coverage;              ///< RPB's coverage set, or SQ-L's final policy.
  std::optional<Quality> quality;    ///< For algorithms that learn a coverage set.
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

/// Thrown by run_set when asked to stop: no run set is returned.
class RunSetStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `runs` runs (run i from derive_seed(base_seed, i)) on `jobs` threads; results in run
/// order. `on_progress`, when set, is called about twice a second and once at the end. When
/// `stop` is given and becomes true (an interrupt seen by `on_progress`), each run stops at the
/// end of its current preference's block, no further run begins, and RunSetStopped is thrown.
std::vector<RunResult> run_set(const RunConfig& config, int runs, std::uint64_t base_seed, int jobs,
                               const std::function<void(const Progress&)>& on_progress = {},
                               const std::atomic<bool>* stop = nullptr);

/// Mean and sample standard deviation (0 for fewer than two values).
struct Stat {
  double mean = 0;
  double sd = 0;
};

/// Mean and standard deviation over values.
Stat stat(const std::vector<double>& values);

/// The run set's figures over runs.
struct Summary {
  std::vector<Stat> gamma_c;       ///< Per preference, over runs.
  std::vector<Stat> gamma_l;       ///< Per preference, over runs.
  std::vector<Stat> loss;          ///< Per change, over runs.
  Stat mean_loss;                  ///< Over runs, of each run's mean loss over its changes.
  std::vector<Stat> greedy_end;    ///< Per preference, over runs (empty without greedy evaluation).
  std::vector<Stat> greedy_start;  ///< Per preference, over runs.
  std::vector<Stat> greedy_loss;   ///< Per change, over runs.
  Stat mean_greedy_loss;           ///< Over runs, of each run's mean greedy loss.
  std::vector<Stat> bootstrapped;  ///< Per change, over runs: the fraction of runs that bootstrapped.
  Stat bootstraps;                 ///< Over runs, the number of changes that bootstrapped.
  std::optional<std::vector<Stat>> quality;  ///< Over runs, in the order of Quality's fields.
};

/// Whether an algorithm learns a coverage set (rather than one policy).
bool learns_coverage_set(Algorithm algorithm);

/// The names of Quality's fields, in order: with quality_values and quality_from_values, the one
/// mapping between a Quality and the files that record it.
const std::vector<std::string>& quality_names();

/// Quality's fields, in the order of quality_names() (cardinalities as doubles).
std::vector<double> quality_values(const Quality& quality);

/// The Quality whose fields are `values`, in the order of quality_names().
Quality quality_from_values(const std::vector<double>& values);

/// Summarises a run set.
Summary summarize(const std::vector<RunResult>& runs);

}  // namespace rpb
