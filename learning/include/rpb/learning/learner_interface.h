// What every learner of the protocol is and takes, below the algorithms and the factory that
// builds them (learner.h): the Learner interface, the settings of each algorithm, and the two
// pieces RPB and RFPB share, the robustness of a policy and the check of the regret metric's
// oracle. rfpb.h and offline.h build on this header, learner.h on them: no algorithm's source
// calls back into the factory's.
#pragma once

#include <functional>
#include <span>

#include "rpb/learning/coverage_set.h"
#include "rpb/learning/distance.h"
#include "rpb/learning/robustness.h"
#include "rpb/learning/sql.h"

namespace rpb {

/// Parameters of RPB.
struct RpbConfig {
  Distance distance = Distance::kEuclidean;
  Robustness robustness = Robustness::kStability;
  double phi = 0.25;  ///< Preference significance threshold, in units of `distance`.
  /// Mean return of the optimal policy for a preference on a layout; needed by regret only.
  std::function<double(const Vector& w, const Layout& layout)> optimal_return;
};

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

/// Throws std::invalid_argument when `kind` is regret and `rpb` has no optimal-return oracle.
void check_regret_oracle(Robustness kind, const RpbConfig& rpb);

/// The robustness of a policy whose last episodes under `w` returned `recent` (RPB, RFPB).
double policy_robustness(Robustness kind, std::span<const double> recent, const Vector& w,
                         const WorldSpec& spec, const RpbConfig& rpb, const Layout* layout);

}  // namespace rpb
