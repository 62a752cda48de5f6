#include "rpb/learning/tlo.h"

#include "episode_loop.h"

namespace rpb {
namespace {

// -1, 0 or 1 as action a's TLO key is smaller than, equal to or larger than b's.
int compare(const QTable& t, int s, int a, int b, const Vector& c) {
  const int m = t.objectives;
  const double* qa = t.vec(s, a);
  const double* qb = t.vec(s, b);
  for (int k = 0; k < m - 1; ++k) {
    const double x = std::min(qa[k], c[k]), y = std::min(qb[k], c[k]);
    if (x != y) return x < y ? -1 : 1;
  }
  if (qa[m - 1] != qb[m - 1]) return qa[m - 1] < qb[m - 1] ? -1 : 1;
  for (int k = 0; k < m - 1; ++k)
    if (qa[k] != qb[k]) return qa[k] < qb[k] ? -1 : 1;
  return 0;
}

}  // namespace

int tlo_choice(const QTable& t, int s, const Vector& thresholds, Rng& rng) {
  int best = 0, ties = 1;
  for (int a = 1; a < t.actions; ++a) {
    const int cmp = compare(t, s, a, best, thresholds);
    if (cmp > 0)
      best = a, ties = 1;
    else if (cmp == 0)
      ++ties;
  }
  if (ties == 1) return best;
  int pick = static_cast<int>(rng.below(static_cast<std::uint32_t>(ties)));
  for (int a = 0; a < t.actions; ++a)
    if (compare(t, s, a, best, thresholds) == 0 && pick-- == 0) return a;
  return best;
}

Episode tlo_learn_episode(World& world, int start, QTable& table, const Vector& thresholds,
                          const SqlConfig& c, Rng& rng) {
  const int m = table.objectives;
  return episode_loop(
      world, start, table.actions, m, true, c.epsilon, rng,
      [&](int s) { return tlo_choice(table, s, thresholds, rng); },
      [&](int s, int a, const StepResult& r) {
        double* q = table.vec(s, a);
        if (r.terminated) {
          for (int k = 0; k < m; ++k) q[k] += c.alpha * (r.reward[k] - q[k]);
        } else {
          const double* next = table.vec(r.state, tlo_choice(table, r.state, thresholds, rng));
          for (int k = 0; k < m; ++k) q[k] += c.alpha * (r.reward[k] + c.gamma * next[k] - q[k]);
        }
        table.visited[static_cast<std::size_t>(s)] = 1;
      });  // `scalarized` is left to the caller, which knows the preference
}

Episode tlo_greedy_episode(World& world, int start, const QTable& table, const Vector& thresholds, Rng& rng) {
  return episode_loop(
      world, start, table.actions, table.objectives, false, 0.0, rng,
      [&](int s) { return tlo_choice(table, s, thresholds, rng); }, [](int, int, const StepResult&) {});
}

}  // namespace rpb
