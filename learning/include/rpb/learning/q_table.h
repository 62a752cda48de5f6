// Tabular action values: the policy parameters of scalarized Q-learning (the paper's pi^k).
//
// A QTable holds the scalarized values Q(s, a) that SQ-L learns and acts on, and beside them the
// per-objective estimates Qv(s, a) of the same greedy policy, so that a policy's value vector is
// known (OLS, TLO and RPB's stored policies need it). Rows that were never updated keep the
// table's initial values. Value type: copyable, comparable with ==.
#pragma once

#include <cstdint>
#include <vector>

#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Scalarized and per-objective action values over a world's states and actions.
struct QTable {
  int states = 0;
  int actions = 0;
  int objectives = 0;
  double init_scalar = 0.0;           ///< Initial Q(s, a) of every entry.
  Vector init_vector;                 ///< Initial Qv(s, a) of every entry.
  std::vector<double> q;              ///< states * actions scalarized values.
  std::vector<double> qv;             ///< states * actions * objectives value vectors.
  std::vector<std::uint8_t> visited;  ///< Per state: 1 once a row was updated.

  /// A table whose every entry starts at `vector` (per objective) and `w . vector` (scalarized).
  static QTable filled(const WorldSpec& spec, const Vector& w, const Vector& vector);

  /// The index of (s, a) in `q`, computed in std::size_t.
  std::size_t entry(int s, int a) const {
    return static_cast<std::size_t>(s) * static_cast<std::size_t>(actions) + static_cast<std::size_t>(a);
  }
  double& at(int s, int a) { return q[entry(s, a)]; }
  double at(int s, int a) const { return q[entry(s, a)]; }
  double* vec(int s, int a) { return &qv[entry(s, a) * static_cast<std::size_t>(objectives)]; }
  const double* vec(int s, int a) const { return &qv[entry(s, a) * static_cast<std::size_t>(objectives)]; }

  /// The greedy action in state `s`; ties are broken uniformly at random with `rng`.
  int greedy(int s, Rng& rng) const;

  /// The greedy action in state `s`, ties broken towards the lowest index (no randomness).
  int greedy(int s) const;

  /// The value vector of the greedy action in state `s`.
  Vector value(int s) const;

  bool operator==(const QTable&) const = default;
};

}  // namespace rpb
