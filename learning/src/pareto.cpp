#include "rpb/learning/pareto.h"

#include <algorithm>
#include <cmath>

#include "rpb/learning/ols.h"
#include "rpb/learning/planning.h"
#include "rpb/learning/preferences.h"
#include "rpb/worlds/registry.h"

namespace rpb {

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
  for (const auto& f : found) values.push_back(f.value);
  std::vector<CcsPoint> ccs;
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
