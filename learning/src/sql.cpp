#include "rpb/learning/sql.h"

#include "episode_loop.h"

#include <cassert>
#include <cmath>

namespace rpb {

double default_gamma(const std::string& world) { return world == "rg" ? 0.95 : 1.0; }

std::string sql_config_problem(const SqlConfig& c) {
  if (!(c.alpha > 0 && c.alpha <= 1)) return "alpha must be in (0, 1]";
  if (!(c.gamma >= 0 && c.gamma <= 1)) return "gamma must be in [0, 1]";
  if (!(c.epsilon >= 0 && c.epsilon <= 1)) return "epsilon must be in [0, 1]";
  return {};
}

QTable initial_table(const WorldSpec& spec, const Vector& w) { return QTable::filled(spec, w, spec.return_max); }

Episode learn_episode(World& world, int start, QTable& table, const Vector& w, const SqlConfig& c, Rng& rng) {
  const int objectives = table.objectives;
  Episode ep = episode_loop(
      world, start, table.actions, objectives, true, c.epsilon, rng, [&](int s) { return table.greedy(s, rng); },
      [&](int s, int a, const StepResult& r) {
        const double rho = w.dot(r.reward);
        double* qv = table.vec(s, a);
        double& q = table.at(s, a);
        if (r.terminated) {
          q += c.alpha * (rho - q);
          for (int k = 0; k < objectives; ++k) qv[k] += c.alpha * (r.reward[k] - qv[k]);
        } else {
          const int next = table.greedy(r.state);
          const double* next_qv = table.vec(r.state, next);
          q += c.alpha * (rho + c.gamma * table.at(r.state, next) - q);
          for (int k = 0; k < objectives; ++k) qv[k] += c.alpha * (r.reward[k] + c.gamma * next_qv[k] - qv[k]);
        }
        table.visited[static_cast<std::size_t>(s)] = 1;
      });
  ep.scalarized = w.dot(ep.returns);
  return ep;
}

Episode greedy_episode(World& world, int start, const QTable& table, const Vector& w, Rng& rng) {
  Episode ep = episode_loop(world, start, table.actions, table.objectives, false, 0.0, rng,
                            [&](int s) { return table.greedy(s, rng); }, [](int, int, const StepResult&) {});
  ep.scalarized = w.dot(ep.returns);
  return ep;
}

}  // namespace rpb
