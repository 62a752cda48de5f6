// Optimistic Linear Support (Roijers, Whiteson and Oliehoek 2014) with a pluggable
// single-objective solver, and the geometry it stands on.
//
// OLS builds a convex coverage set (CCS) of value vectors. It starts from the extremum weights;
// for the weight of highest priority it asks the solver for an optimal value vector; if that
// vector improves on the current set at the weight (by more than epsilon) it joins the set. The
// candidates are the corner weights of the set's upper envelope u(w) = max_{v in S} w . v; the
// priority of a corner weight w_c is its optimistic improvement, max { w_c . v : w' . v <= u*(w')
// for every visited w' } - u(w_c), with u*(w') the value found at w'. OLS stops when no candidate's
// priority exceeds epsilon. Corner weights and the optimistic bound are vertices of small
// polyhedra, found by enumerating every choice of active constraints: exact for any number of
// objectives, quick for the few dozen vectors of these tasks.
#pragma once

#include <functional>
#include <vector>

#include "rpb/worlds/world.h"

namespace rpb {

/// Corner weights closer than this (in every entry) are the same weight.
inline constexpr double kSameWeightTolerance = 1e-12;

/// Weight entries within this of 0 or 1 are snapped onto the simplex's faces.
inline constexpr double kSimplexSnap = 1e-12;

/// The vertices of {x : A x <= b} in dimension A.cols(), each found by solving one choice of
/// A.cols() constraints with equality (duplicates removed). Its tolerances (rank, feasibility,
/// duplicates) are relative to 1 + max |b| in every coordinate alike: callers measure the
/// coordinates of x in units of one common scale.
std::vector<Eigen::VectorXd> polyhedron_vertices(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

/// The corner weights of the upper envelope of `values` over the weight simplex, including the
/// simplex's own corners. Each returned weight sums to 1.
std::vector<Vector> corner_weights(const std::vector<Vector>& values, int objectives);

/// The optimistic value at `w` given the best scalarized values found at visited weights:
/// max { w . v : visited[k] . v <= found[k] for every k }. The visited weights must include every
/// extremum weight (so that the maximum is bounded).
double optimistic_value(const Vector& w, const std::vector<Vector>& visited,
                        const std::vector<double>& found);

/// The upper envelope max_{v in values} w . v (minus infinity for an empty set).
double envelope(const std::vector<Vector>& values, const Vector& w);

/// One member of a coverage set found by OLS, with what the solver returned for it.
template <class Policy>
struct OlsPoint {
  Vector value;   ///< The value vector.
  Vector weight;  ///< The weight the solver was asked at.
  Policy policy;  ///< What the solver returned with it.
};

/// Parameters of OLS.
struct OlsConfig {
  double epsilon = 1e-6;     ///< Improvements and priorities at most this are ignored.
  int max_iterations = 200;  ///< Solver calls at most.
};

/// Runs OLS with `solve(w)` returning {value vector, policy} for weight w.
template <class Policy>
std::vector<OlsPoint<Policy>> ols(int objectives,
                                  const std::function<std::pair<Vector, Policy>(const Vector&)>& solve,
                                  const OlsConfig& config = {}) {
  std::vector<OlsPoint<Policy>> set;
  std::vector<Vector> values, visited;
  std::vector<double> found;
  std::vector<std::pair<Vector, double>> queue;  // weight, priority
  for (int m = 0; m < objectives; ++m) {
    Vector e = Vector::Zero(objectives);
    e[m] = 1.0;
    queue.push_back({e, 1e300});
  }
  for (int iteration = 0; iteration < config.max_iterations && !queue.empty(); ++iteration) {
    std::size_t top = 0;
    for (std::size_t i = 1; i < queue.size(); ++i)
      if (queue[i].second > queue[top].second) top = i;
    const Vector w = queue[top].first;
    queue.erase(queue.begin() + static_cast<std::ptrdiff_t>(top));
    auto [value, policy] = solve(w);
    visited.push_back(w);
    found.push_back(std::max(w.dot(value), envelope(values, w)));
    if (w.dot(value) > envelope(values, w) + config.epsilon) {
      values.push_back(value);
      set.push_back({value, w, std::move(policy)});
    }
    // The candidates: corner weights of the new envelope not yet visited, by optimistic priority.
    const bool extrema_done = static_cast<int>(visited.size()) >= objectives;
    queue.erase(std::remove_if(queue.begin(), queue.end(), [](const auto& q) { return q.second < 1e299; }),
                queue.end());
    if (!extrema_done) continue;
    for (const Vector& c : corner_weights(values, objectives)) {
      bool seen = false;
      for (const Vector& v : visited) seen = seen || (v - c).cwiseAbs().maxCoeff() < kSameWeightTolerance;
      if (seen) continue;
      const double priority = optimistic_value(c, visited, found) - envelope(values, c);
      if (priority > config.epsilon) queue.push_back({c, priority});
    }
  }
  return set;
}

}  // namespace rpb
