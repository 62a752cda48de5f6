// The offline comparison algorithms of the paper: OLS over SQ-L and TLO, each with an offline
// phase that trains a coverage set "until convergence" and an execution phase that follows the
// preference schedule.
//
// Offline phase (in a stationary copy of the run's world):
// - OLS (ols.h) asks SQ-L, trained until convergence (ConvergenceConfig) from a fresh table, for
//   each weight OLS visits, moved slightly inside the simplex (interior_weight) so that no
//   objective is ignored; the greedy policy's evaluated value vector is the solver's answer. The
//   policies OLS keeps form the set.
// - TLO first trains the two lexicographic extremes (threshold +inf: objective 0 first; -inf:
//   the last objective first) to find the range of objective 0's value, then trains one policy
//   per threshold evenly spaced over that range (`tlo_thresholds`, ends included).
// Execution phase: for each new preference w, the stored policy with the best w . V is chosen;
// it is then followed greedily (OLS: its own scalarized greedy actions; TLO: its thresholded
// choices) or, with `learn_in_execution`, SQ-L continues from its values re-scalarized for w
// (Q = w . Qv).
#pragma once

#include <memory>

#include "rpb/learning/learner_interface.h"

namespace rpb {

/// The action a stored policy takes in `state`: TLO's thresholded choice when the policy has
/// thresholds, else the greedy action of its scalarized values.
int stone_action(const SteppingStone& stone, int state, Rng& rng);

/// Mean discounted return per objective of `episodes` episodes of `act` (state, rng) -> action.
Vector evaluate_policy(World& world, const std::function<int(int, Rng&)>& act, double gamma, int episodes,
                       Rng& rng);

/// Trains by calling `learn()` in blocks until `evaluate()` (a value vector, summarised by
/// `score`) converges; returns the last evaluation.
Vector train_until_converged(const ConvergenceConfig& config, const std::function<void()>& learn,
                             const std::function<Vector()>& evaluate,
                             const std::function<double(const Vector&)>& score);

/// `w` moved into the simplex so that every entry is at least `floor`: (1 - M floor) w + floor.
Vector interior_weight(const Vector& w, double floor);

/// OLS over SQ-L; `init_seed` seeds its random initial values.
std::unique_ptr<Learner> make_ols_learner(const WorldSpec& spec, const LearnerConfig& config,
                                          std::uint64_t init_seed);

/// TLO over a set of thresholds; `init_seed` seeds its random initial values.
std::unique_ptr<Learner> make_tlo_learner(const WorldSpec& spec, const LearnerConfig& config,
                                          std::uint64_t init_seed);

}  // namespace rpb
