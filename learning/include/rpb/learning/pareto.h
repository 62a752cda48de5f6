// The exact convex coverage set of a layout (OLS over exact planning), and the measures of a
// coverage set's quality against it.
//
// Quality measures, for a learned set S of value vectors and the true CCS C:
// - hypervolume: the volume dominated by S and bounded below by a reference point (exact, any
//   number of objectives, by slicing);
// - expected utility: the mean over a set of weights of max_{v in S} w . v;
// - maximum utility loss: the largest max_{c in C} w . c - max_{v in S} w . v over those weights;
// - cardinality: |S|, the number of distinct value vectors.
#pragma once

#include <vector>

#include "rpb/worlds/layout.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Improvements OLS ignores in the exact CCS, and the relative slack with which a point counts as
/// optimal at a corner weight.
inline constexpr double kExactCcsTolerance = 1e-9;

/// One point of a convex coverage set with the weights it is optimal for.
struct CcsPoint {
  Vector value;                 ///< Expected discounted return per objective.
  Vector weight_from;           ///< Of `corners`, the one with the smallest first-objective weight.
  Vector weight_to;             ///< ... and the one with the largest (with two objectives: its range).
  std::vector<Vector> corners;  ///< The corner weights of the CCS's envelope at which it is optimal.
};

/// The exact minimal CCS of `layout` with discount `gamma` (any number of objectives), ordered by
/// increasing weight of the first objective.
std::vector<CcsPoint> exact_ccs(const Layout& layout, double gamma);

/// The most vector comparisons the Pareto planner may make (several seconds on one core).
inline constexpr double kParetoBudget = 1e9;

/// The exact Pareto front of `layout` with discount `gamma` in [0, 1]: the value vectors, from the
/// start state, of the deterministic policies (they may depend on time and on the random outcomes
/// seen) that no other such policy dominates, ordered by increasing first objective (then the next).
///
/// Backward induction over sets of vectors on the planning model (rpb/learning/planning.h): at each
/// (t, cell, s) the non-dominated vectors of all actions, where an action's vectors are the
/// probability-weighted sums, over its enumerated outcomes, of the reward plus gamma times one vector
/// of the outcome's own set (the policy may continue differently after each outcome). A sum is
/// pruned to its non-dominated part after each outcome, which loses nothing: dominance survives
/// adding the same vector. Vectors equal within kExactCcsTolerance of the returns' scale count once.
/// exact_ccs is the part of this front that is optimal for some linear preference.
/// Throws std::invalid_argument for a layout rpb cannot plan over (planning_problem), or once its
/// comparisons of vectors exceed kParetoBudget (a stochastic world's front can grow quickly).
std::vector<Vector> exact_pareto_front(const Layout& layout, double gamma);

/// Hypervolume of the points dominated by `points` and dominating `reference`.
double hypervolume(const std::vector<Vector>& points, const Vector& reference);

/// `count` evenly spaced weights on the two-objective simplex, or, for more objectives, `count`
/// weights drawn uniformly from the simplex with a fixed seed.
std::vector<Vector> evaluation_weights(int objectives, int count);

/// Mean over `weights` of max_{v in points} w . v.
double expected_utility(const std::vector<Vector>& points, const std::vector<Vector>& weights);

/// Largest loss of utility of `points` against `truth` over `weights`.
double max_utility_loss(const std::vector<Vector>& points, const std::vector<Vector>& truth,
                        const std::vector<Vector>& weights);

}  // namespace rpb
