// The algorithms of the paper's protocol behind one interface: SQ-L that re-initialises at each
// preference change (`sql`), SQ-L that keeps its last policy (`sql-keep`), Robust Policy
// Bootstrapping (`rpb`, paper Algorithm 2), and the comparison algorithms `ols`, `tlo` and
// `rfpb` (offline.h, rfpb.h).
//
// The protocol tells a Learner when a preference begins, passing the scalarized returns of the
// previous preference's last episodes (the window), and asks it for learning episodes; at the end
// it asks for the coverage set. Between learning episodes the protocol may ask for the current
// policy's greedy action (`act`) to evaluate it without learning. RPB on a change of preference
// w_{t-1} -> w_t:
//   if d(w_t, w_{t-1}) > phi:
//     p* = the stored policy nearest w_{t-1} among those with d(w*, w_{t-1}) <= phi
//     no p*: store <Q, w_{t-1}, beta>;  beta(current) > beta(p*): replace p* with it
//     continue from the stored policy nearest w_t
//   else continue from the current policy.
// At the end of a run the same store-or-replace step is applied for the last preference, so that
// the saved set covers every region visited.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rpb/learning/coverage_set.h"
#include "rpb/learning/distance.h"
#include "rpb/learning/robustness.h"
#include "rpb/learning/sql.h"

namespace rpb {

/// The algorithms a run can use.
enum class Algorithm { kRpb, kSql, kSqlKeep, kOls, kTlo, kRfpb };

/// Parses "rpb", "sql", "sql-keep", "ols", "tlo" or "rfpb".
std::optional<Algorithm> parse_algorithm(std::string_view name);

/// The name of an algorithm.
std::string_view algorithm_name(Algorithm algorithm);

/// Parameters of RPB.
struct RpbConfig {
  Distance distance = Distance::kEuclidean;
  Robustness robustness = Robustness::kStability;
  double phi = 0.25;  ///< Preference significance threshold, in units of `distance`.
  /// Mean return of the optimal policy for a preference on a layout; needed by regret only.
  std::function<double(const Vector& w, const Layout& layout)> optimal_return;
};

/// Why an RPB config is invalid for `objectives` objectives, or empty. (The regret metric's
/// optimum is checked where a learner is built: the protocol supplies it.)
std::string rpb_config_problem(const RpbConfig& config, int objectives);

/// How long an offline phase trains one policy: blocks of `block` learning episodes, each
/// followed by `eval_episodes` greedy evaluation episodes; converged, once `min_episodes` have
/// run, when the evaluated value changed by at most `tolerance` (relative) over `patience`
/// blocks in a row, or after `max_episodes`.
struct ConvergenceConfig {
  int min_episodes = 800;  ///< The paper's budget per preference.
  int block = 100;
  int eval_episodes = 10;
  int patience = 3;
  double tolerance = 1e-3;
  int max_episodes = 3000;
};

/// Parameters of the offline algorithms OLS and TLO.
struct OfflineConfig {
  ConvergenceConfig convergence;
  bool learn_in_execution = false;  ///< Keep learning (SQ-L) from the chosen policy in execution.
  double ols_epsilon = 1e-6;        ///< OLS's improvement threshold.
  int ols_max_iterations = 30;      ///< Solver calls of OLS at most.
  /// OLS asks SQ-L for the weight moved this far into the simplex, every entry at least
  /// `ols_weight_floor` (w' = (1 - M f) w + f), so that no objective is ever ignored outright
  /// (docs/algorithms.md); 0 asks at the corner weights themselves.
  double ols_weight_floor = 0.01;
  int tlo_thresholds = 6;  ///< Thresholds of TLO's offline phase.
};

/// Parameters of RFPB (rfpb.h).
struct RfpbConfig {
  int regions = 5;  ///< Fuzzy regions along each objective's weight (>= 2).
  double membership =
      0.5;  ///< A preference belongs to the regions where its membership is at least this, in (0, 1].
  Robustness robustness = Robustness::kStability;
};

/// Everything a learner may need.
struct LearnerConfig {
  SqlConfig sql;
  RpbConfig rpb;
  OfflineConfig offline;
  RfpbConfig rfpb;
};

/// An algorithm of the protocol.
class Learner {
 public:
  virtual ~Learner() = default;
  /// Whether the algorithm has an offline phase (OLS, TLO) to run before the schedule.
  virtual bool has_offline_phase() const { return false; }
  /// Runs the offline phase in `world` (a stationary copy of the run's world, already reset).
  virtual void prepare(World& world, Rng& rng) { (void)world, (void)rng; }
  /// A preference begins; `recent` holds the scalarized returns (under the previous preference)
  /// of the previous preference's last episodes, empty for the first preference. Returns whether
  /// the change bootstrapped: the learner replaced its policy from its coverage set (RPB, RFPB).
  virtual bool begin_preference(const Vector& w, std::span<const double> recent) = 0;
  /// Runs one learning episode from `start` (the state of the caller's reset of `world`).
  virtual Episode episode(World& world, int start, Rng& rng) = 0;
  /// The current policy's greedy action in `state` (epsilon 0, no learning); ties use `rng`.
  virtual int act(int state, Rng& rng) const = 0;
  /// Ends the run and returns what it learned.
  virtual CoverageSet finish(std::span<const double> recent) = 0;
};

/// Builds a learner for a world; `init_seed` seeds the stream that random initial values are
/// drawn from. Throws std::invalid_argument for an invalid config.
std::unique_ptr<Learner> make_learner(Algorithm algorithm, const WorldSpec& spec, const LearnerConfig& config,
                                      std::uint64_t init_seed = 0);

/// The most changes of `schedule` at which `algorithm` can bootstrap, that is hand over another
/// policy than the current one: RPB at a change of distance above phi whose nearest stored policy
/// is not the one just stored (at the first such change it always is), RFPB at a change out of
/// the previous preference's regions whose blend holds another region's (or an older) policy;
/// over both outcomes of every robustness comparison, which the schedule alone does not decide.
/// -1 for the algorithms that never bootstrap (SQ-L, and OLS and TLO, which select instead).
int bootstrapping_changes(Algorithm algorithm, const LearnerConfig& config,
                          const std::vector<Vector>& schedule);

/// Throws std::invalid_argument when `kind` is regret and `rpb` has no optimal-return oracle.
void check_regret_oracle(Robustness kind, const RpbConfig& rpb);

/// The robustness of a policy whose last episodes under `w` returned `recent` (RPB, RFPB).
double policy_robustness(Robustness kind, std::span<const double> recent, const Vector& w,
                         const WorldSpec& spec, const RpbConfig& rpb, const Layout* layout);

/// The store-or-replace step of RPB (Algorithm 2, lines 3-8) on a coverage set: `candidate` is
/// the policy of the region just left. Returns the index it was stored at, or -1 if not stored.
int store_or_replace(CoverageSet& set, SteppingStone candidate, Distance distance, double phi);

}  // namespace rpb
