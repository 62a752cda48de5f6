#include "rpb/learning/pareto.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rpb/learning/ols.h"
#include "rpb/learning/planning.h"
#include "rpb/learning/preferences.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/planning_model.h"
#include "rpb/worlds/registry.h"

namespace rpb {
namespace {

// A set of value vectors of `m` objectives, stored flat (vector i at [i*m, i*m + m)).
struct VectorSet {
  std::vector<double> flat;
  std::size_t size(int m) const { return flat.size() / static_cast<std::size_t>(m); }
};

// Whether `a` is at least `b` in every objective, within kExactCcsTolerance relative to both.
bool weakly_dominates(const double* a, const double* b, int m) {
  for (int j = 0; j < m; ++j)
    if (a[j] < b[j] - kExactCcsTolerance * (1.0 + std::max(std::abs(a[j]), std::abs(b[j])))) return false;
  return true;
}

// Adds `v` to the non-dominated set `set` unless a member weakly dominates it; the members it
// weakly dominates leave. Returns the number of members compared with.
double insert_nondominated(VectorSet& set, const double* v, int m) {
  const std::size_t n = set.size(m);
  const auto mm = static_cast<std::size_t>(m);
  for (std::size_t i = 0; i < n; ++i)
    if (weakly_dominates(&set.flat[i * mm], v, m)) return static_cast<double>(i + 1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (weakly_dominates(v, &set.flat[i * mm], m)) continue;
    if (kept != i) std::copy_n(&set.flat[i * mm], mm, &set.flat[kept * mm]);
    ++kept;
  }
  set.flat.resize(kept * mm);
  set.flat.insert(set.flat.end(), v, v + m);
  return 2.0 * static_cast<double>(n);
}

[[noreturn]] void throw_beyond_budget(const Layout& layout) {
  throw std::invalid_argument(fmt::format(
      "the Pareto front of this {}x{} {} layout needs more than {:.3g} vector comparisons; its convex "
      "coverage set is within reach (rpb pareto --front ccs; in Python convex_coverage_set)",
      layout.rows, layout.cols, excerpt(layout.world), kParetoBudget));
}

}  // namespace

std::vector<Vector> exact_pareto_front(const Layout& layout, double gamma) {
  if (!(gamma >= 0 && gamma <= 1)) throw std::invalid_argument("gamma must be in [0, 1]");
  if (const std::string problem = planning_problem(layout); !problem.empty())
    throw std::invalid_argument(problem);
  const auto model = planning_model(layout);
  const int m = model->objectives();
  const auto mm = static_cast<std::size_t>(m);
  const int extras = model->states();
  const auto index = [extras](int cell, int state) {
    return static_cast<std::size_t>(cell) * static_cast<std::size_t>(extras) +
           static_cast<std::size_t>(state);
  };
  const auto size = static_cast<std::size_t>(layout.cell_count()) * static_cast<std::size_t>(extras);
  // The sets at time t + 1 (`next`) and t (`now`); past the horizon every set is {0}.
  std::vector<VectorSet> next(size, VectorSet{std::vector<double>(mm, 0.0)}), now(size);
  const VectorSet zero{std::vector<double>(mm, 0.0)};
  std::vector<PlannedOutcome> outcomes;
  std::vector<double> candidate(mm);
  VectorSet sum, extended;
  double compared = 0;  // vector comparisons: the planner's work
  for (int t = model->horizon() - 1; t >= 0; --t) {
    for (int cell = 0; cell < layout.cell_count(); ++cell) {
      if (layout.is_solid(cell)) continue;
      for (int x = 0; x < extras; ++x) {
        VectorSet& out = now[index(cell, x)];
        out.flat.clear();
        for (int a = 0; a < kActionCount; ++a) {
          outcomes.clear();
          model->outcomes(cell, x, a, t, outcomes);
          sum = zero;
          for (const PlannedOutcome& o : outcomes) {
            const VectorSet& after = o.terminal ? zero : next[index(o.cell, o.state)];
            const std::size_t ns = sum.size(m), na = after.size(m);
            extended.flat.clear();
            for (std::size_t i = 0; i < ns; ++i)
              for (std::size_t j = 0; j < na; ++j) {
                for (std::size_t k = 0; k < mm; ++k)
                  candidate[k] = sum.flat[i * mm + k] + o.p * (o.reward[static_cast<Eigen::Index>(k)] +
                                                               gamma * after.flat[j * mm + k]);
                compared += insert_nondominated(extended, candidate.data(), m);
                if (compared > kParetoBudget) throw_beyond_budget(layout);
              }
            std::swap(sum, extended);
          }
          for (std::size_t i = 0; i < sum.size(m); ++i)
            compared += insert_nondominated(out, &sum.flat[i * mm], m);
          if (compared > kParetoBudget) throw_beyond_budget(layout);
        }
      }
    }
    std::swap(now, next);
  }
  const VectorSet& start = next[index(layout.start, model->start_state())];
  std::vector<Vector> front;
  for (std::size_t i = 0; i < start.size(m); ++i)
    front.emplace_back(Eigen::Map<const Vector>(&start.flat[i * mm], m));
  std::sort(front.begin(), front.end(), [](const Vector& a, const Vector& b) {
    return std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(), b.data() + b.size());
  });
  return front;
}

std::vector<CcsPoint> exact_ccs(const Layout& layout, double gamma) {
  const auto objectives = static_cast<int>(world_definition(layout.world).objectives.size());
  // Each weight is planned once (OLS asks for the extremum weights again).
  std::vector<std::pair<Vector, Vector>> planned;
  const auto value_at = [&](const Vector& w) -> Vector {
    for (const auto& [u, v] : planned)
      if (u == w) return v;
    planned.emplace_back(w, plan(layout, w, gamma).value);
    return planned.back().second;
  };
  // Every tolerance is relative to the magnitude of the returns (seen at the extremum weights):
  // planned values carry rounding of that order, so absolute tolerances fail for large values.
  double scale = 1.0;
  for (int m = 0; m < objectives; ++m)
    scale = std::max(scale, value_at(Vector::Unit(objectives, m)).cwiseAbs().maxCoeff());
  const double tolerance = kExactCcsTolerance * scale;
  const auto found = ols<int>(
      objectives,
      [&](const Vector& w) {
        return std::pair<Vector, int>{value_at(w), 0};
      },
      OlsConfig{.epsilon = tolerance});
  std::vector<Vector> values;
  values.reserve(found.size());
  for (const auto& f : found) values.push_back(f.value);
  std::vector<CcsPoint> ccs;
  ccs.reserve(values.size());
  for (const Vector& v : values)
    ccs.push_back({.value = v,
                   .weight_from = Vector::Constant(objectives, 2.0),
                   .weight_to = Vector::Constant(objectives, -1.0)});
  // Each corner of the final envelope extends the range of every point that attains it there.
  for (const Vector& c : corner_weights(values, objectives)) {
    const double top = envelope(values, c);
    for (CcsPoint& p : ccs) {
      if (c.dot(p.value) < top - tolerance) continue;
      p.corners.push_back(c);
      if (c[0] < p.weight_from[0]) p.weight_from = c;
      if (c[0] > p.weight_to[0]) p.weight_to = c;
    }
  }
  std::sort(ccs.begin(), ccs.end(),
            [](const CcsPoint& a, const CcsPoint& b) { return a.weight_from[0] < b.weight_from[0]; });
  return ccs;
}

double hypervolume(const std::vector<Vector>& points, const Vector& reference) {
  const Eigen::Index m = reference.size();
  std::vector<Vector> kept;
  for (const Vector& p : points)
    if ((p.array() > reference.array()).all()) kept.push_back(p);
  if (kept.empty()) return 0.0;
  if (m == 1) {
    double best = reference[0];
    for (const Vector& p : kept) best = std::max(best, p[0]);
    return best - reference[0];
  }
  // Slice along the last objective: between consecutive levels, the (m-1)-volume of the points
  // that reach at least that level.
  std::sort(kept.begin(), kept.end(), [m](const Vector& a, const Vector& b) { return a[m - 1] > b[m - 1]; });
  double volume = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const double upper = kept[i][m - 1];
    const double lower = i + 1 < kept.size() ? kept[i + 1][m - 1] : reference[m - 1];
    if (upper <= lower) continue;
    std::vector<Vector> slice;
    for (std::size_t j = 0; j <= i; ++j) slice.push_back(kept[j].head(m - 1));
    volume += (upper - lower) * hypervolume(slice, reference.head(m - 1));
  }
  return volume;
}

std::vector<Vector> evaluation_weights(int objectives, int count) {
  if (objectives != 2) return random_preferences(count, objectives, 0x45555f57);
  std::vector<Vector> weights;
  for (int i = 0; i < count; ++i) {
    const double w = count > 1 ? static_cast<double>(i) / (count - 1) : 0.5;
    weights.push_back(Vector{{w, 1.0 - w}});
  }
  return weights;
}

double expected_utility(const std::vector<Vector>& points, const std::vector<Vector>& weights) {
  double sum = 0;
  for (const Vector& w : weights) sum += envelope(points, w);
  return sum / static_cast<double>(weights.size());
}

double max_utility_loss(const std::vector<Vector>& points, const std::vector<Vector>& truth,
                        const std::vector<Vector>& weights) {
  double worst = 0;
  for (const Vector& w : weights) worst = std::max(worst, envelope(truth, w) - envelope(points, w));
  return worst;
}

}  // namespace rpb
