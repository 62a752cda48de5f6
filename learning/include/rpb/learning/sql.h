// Scalarized Q-learning (SQ-L, paper Algorithm 1): tabular, epsilon-greedy, on the scalarized
// reward rho = w . r, with per-objective estimates learned beside it.
//
// Update, for a transition (s, a, r, s'):
//   Q(s, a)  += alpha [w . r + gamma max_a' Q(s', a') - Q(s, a)]
//   Qv(s, a) += alpha [r + gamma Qv(s', a*) - Qv(s, a)],  a* = argmax_a' Q(s', a')
// with no bootstrap from a terminal s' (a truncated episode still bootstraps: its last state is
// not terminal). Defaults (docs/algorithms.md): alpha 0.3, gamma 1 (the paper's tasks are
// episodic and its fronts undiscounted), epsilon 0.1. Initial values (InitialValues) are
// optimistic by default: every entry starts at the world's upper bound of the return,
// Qv = return_max and Q = w . return_max, so that exploration reaches the distant treasures of
// Deep Sea Treasure; zero and random (the paper's "random policy initialization") are the other
// choices. Every choice keeps Q = w . Qv at the start. Ties between equal values are broken
// uniformly at random.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rpb/learning/q_table.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// How a fresh table's entries start.
enum class InitKind : std::uint8_t {
  kOptimistic,  ///< Qv = the world's return_max (an upper bound of every return).
  kZero,        ///< Qv = 0.
  kRandom,      ///< Each entry of Qv uniform on [low, high), drawn from the learner's init stream.
};

/// The initial values of SQ-L's tables (Q = w . Qv for every choice).
struct InitialValues {
  InitKind kind = InitKind::kOptimistic;
  double low = 0.0;     ///< Random: lower bound of each per-objective entry.
  double high = 1.0;    ///< Random: upper bound (exclusive) of each per-objective entry.
  bool bounds = false;  ///< Random: use each objective's [return_min, return_max) instead of [low, high).
  bool operator==(const InitialValues&) const = default;
};

/// Parses "optimistic", "zero", "random" (random:0,1), "random:LO,HI" (LO < HI, finite) or
/// "random:bounds" (each objective between the world's return bounds); nullopt otherwise.
std::optional<InitialValues> parse_initial_values(std::string_view text);

/// The text that parse_initial_values reads back as `init` ("random:0,1" for random).
std::string initial_values_name(const InitialValues& init);

/// Parameters of SQ-L.
struct SqlConfig {
  double alpha = 0.3;    ///< Learning rate.
  double gamma = 1.0;    ///< Discount factor.
  double epsilon = 0.1;  ///< Probability of a uniformly random action.
  InitialValues init;    ///< How every fresh table starts (also RPB's first, OLS's and TLO's).
  bool operator==(const SqlConfig&) const = default;
};

/// The discount rpb uses for a world unless told otherwise (its registry entry): 1 (the paper's
/// fronts are undiscounted), except where no objective counts time (rg), so that circling forever
/// would cost nothing and an optimistic learner could settle on it.
double default_gamma(const std::string& world);

/// Why a config is invalid, or empty.
std::string sql_config_problem(const SqlConfig& config);

/// What one episode produced.
struct Episode {
  Vector returns;         ///< Undiscounted return per objective.
  double scalarized = 0;  ///< w . returns.
  int steps = 0;
  bool terminated = false;
};

/// A fresh table of SQ-L for preference `w`, initialised as `init` says; random values are drawn
/// from `rng` (the learner's initialisation stream, apart from its learning stream).
QTable initial_table(const WorldSpec& spec, const Vector& w, const InitialValues& init, Rng& rng);

/// A fresh optimistic table (InitKind::kOptimistic needs no generator).
QTable initial_table(const WorldSpec& spec, const Vector& w);

/// Runs one learning episode of SQ-L under preference `w` from `start`, the state the caller's
/// reset of `world` returned, updating `table`.
Episode learn_episode(World& world, int start, QTable& table, const Vector& w, const SqlConfig& config,
                      Rng& rng);

/// Runs one episode of the greedy policy of `table` from `start` without learning (epsilon 0).
Episode greedy_episode(World& world, int start, const QTable& table, const Vector& w, Rng& rng);

}  // namespace rpb
