#include "rpb/learning/model_gap.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace rpb {

PlayStats play_policy(World& world, const PlayPolicy& policy, const Vector& w, double gamma, int episodes,
                      std::uint64_t seed) {
  const auto objectives = static_cast<Eigen::Index>(world.spec().objectives.size());
  PlayStats stats{.episodes = episodes, .mean = Vector::Zero(objectives)};
  Rng rng(derive_seed(seed, 1));
  std::vector<double> scalarized;
  scalarized.reserve(static_cast<std::size_t>(std::max(episodes, 0)));
  for (int e = 0; e < episodes; ++e) {
    int state = world.reset(e == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt);
    Vector ret = Vector::Zero(objectives);
    double discount = 1.0;
    StepResult r;
    int step = 0;
    do {
      r = world.step(policy(world, state, step, rng));
      ret += discount * r.reward;
      discount *= gamma;
      state = r.state;
      ++step;
    } while (!r.terminated && !r.truncated);
    stats.mean += ret;
    scalarized.push_back(w.dot(ret));
  }
  if (episodes == 0) return stats;
  const double n = episodes;
  stats.mean /= n;
  if (std::all_of(scalarized.begin(), scalarized.end(), [&](double s) { return s == scalarized.front(); })) {
    stats.scalarized = scalarized.front();  // equal returns: their value and no error, exactly
    return stats;
  }
  double sum = 0.0;
  for (const double s : scalarized) sum += s;
  stats.scalarized = sum / n;
  double squares = 0.0;
  for (const double s : scalarized) squares += (s - stats.scalarized) * (s - stats.scalarized);
  stats.standard_error = std::sqrt(squares / (n - 1) / n);
  return stats;
}

PlayPolicy planned_play(const PlannedPolicy& policy) {
  return [&policy](const World& world, int /*state*/, int step, Rng& /*rng*/) {
    const PlanPosition p = world.plan_position();
    return policy.action(step, p.cell, p.state);
  };
}

}  // namespace rpb
