// Thresholded lexicographic ordering (TLO; Gabor, Kalmar and Szepesvari 1998) over vector
// Q-values, and its learning rule.
//
// Objectives are taken in priority order (the world's objective order); every objective but the
// last has a threshold C_i. Action a is preferred to b when its thresholded values
// (min(Qv_0, C_0), ..., min(Qv_{M-2}, C_{M-2}), Qv_{M-1}) are lexicographically larger; ties are
// broken on the raw values (Qv_0, ..., Qv_{M-2}) lexicographically, then uniformly at random.
// Learning: Qv(s, a) += alpha [r + gamma Qv(s', a*) - Qv(s, a)] with a* TLO's choice in s'.
// Thresholds bound the expected return still to come from the state (Gabor et al.'s
// formulation), not the return accumulated so far.
#pragma once

#include "rpb/learning/sql.h"

namespace rpb {

/// TLO's choice in state `s` of `table` for `thresholds` (one per objective but the last).
int tlo_choice(const QTable& table, int s, const Vector& thresholds, Rng& rng);

/// Runs one learning episode of TLO from `start`, updating the vector values of `table`.
Episode tlo_learn_episode(World& world, int start, QTable& table, const Vector& thresholds,
                          const SqlConfig& config, Rng& rng);

/// Runs one episode of TLO's greedy choices from `start` without learning.
Episode tlo_greedy_episode(World& world, int start, const QTable& table, const Vector& thresholds, Rng& rng);

}  // namespace rpb
