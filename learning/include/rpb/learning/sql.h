// Scalarized Q-learning (SQ-L, paper Algorithm 1): tabular, epsilon-greedy, on the scalarized
// reward rho = w . r, with per-objective estimates learned beside it.
//
// Update, for a transition (s, a, r, s'):
//   Q(s, a)  += alpha [w . r + gamma max_a' Q(s', a') - Q(s, a)]
//   Qv(s, a) += alpha [r + gamma Qv(s', a*) - Qv(s, a)],  a* = argmax_a' Q(s', a')
// with no bootstrap from a terminal s' (a truncated episode still bootstraps: its last state is
// not terminal). Defaults (docs/algorithms.md): alpha 0.3, gamma 1 (the paper's tasks are
// episodic and its fronts undiscounted), epsilon 0.1, and optimistic initial values: every entry
// starts at the world's upper bound of the return, Qv = return_max and Q = w . return_max, so
// that exploration reaches the distant treasures of Deep Sea Treasure. Ties between equal values
// are broken uniformly at random.
#pragma once

#include <cstdint>

#include "rpb/learning/q_table.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Parameters of SQ-L.
struct SqlConfig {
  double alpha = 0.3;    ///< Learning rate.
  double gamma = 1.0;    ///< Discount factor.
  double epsilon = 0.1;  ///< Probability of a uniformly random action.
};

/// The discount rpb uses for a world unless told otherwise: 1 (the paper's fronts are
/// undiscounted), except 0.95 for rg, where no objective counts time, so that with gamma 1
/// circling forever would cost nothing and an optimistic learner could settle on it.
double default_gamma(const std::string& world);

/// Why a config is invalid, or empty.
std::string sql_config_problem(const SqlConfig& config);

/// What one episode produced.
struct Episode {
  Vector returns;        ///< Undiscounted return per objective.
  double scalarized = 0; ///< w . returns.
  int steps = 0;
  bool terminated = false;
};

/// The initial table of SQ-L for preference `w`: optimistic, at the world's return bounds.
QTable initial_table(const WorldSpec& spec, const Vector& w);

/// Runs one learning episode of SQ-L under preference `w` from `start`, the state the caller's
/// reset of `world` returned, updating `table`.
Episode learn_episode(World& world, int start, QTable& table, const Vector& w, const SqlConfig& config, Rng& rng);

/// Runs one episode of the greedy policy of `table` from `start` without learning (epsilon 0).
Episode greedy_episode(World& world, int start, const QTable& table, const Vector& w, Rng& rng);

}  // namespace rpb
