#include "rpb/learning/sql.h"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

#include "episode_loop.h"
#include "rpb/worlds/parse.h"
#include "rpb/worlds/registry.h"

namespace rpb {

double default_gamma(const std::string& world) { return world_definition(world).default_gamma; }

std::string sql_config_problem(const SqlConfig& c) {
  if (!(c.alpha > 0 && c.alpha <= 1)) return "alpha must be in (0, 1]";
  if (!(c.gamma >= 0 && c.gamma <= 1)) return "gamma must be in [0, 1]";
  if (!(c.epsilon >= 0 && c.epsilon <= 1)) return "epsilon must be in [0, 1]";
  return {};
}

std::optional<InitialValues> parse_initial_values(std::string_view text) {
  if (text == "optimistic") return InitialValues{.kind = InitKind::kOptimistic};
  if (text == "zero") return InitialValues{.kind = InitKind::kZero};
  if (text == "random") return InitialValues{.kind = InitKind::kRandom};
  constexpr std::string_view kPrefix = "random:";
  if (!text.starts_with(kPrefix)) return std::nullopt;
  if (text == "random:bounds") return InitialValues{.kind = InitKind::kRandom, .bounds = true};
  const std::string_view range = text.substr(kPrefix.size());
  const auto comma = range.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const auto low = parse_number(range.substr(0, comma)), high = parse_number(range.substr(comma + 1));
  if (!low || !high || !std::isfinite(*low) || !std::isfinite(*high) || !(*low < *high)) return std::nullopt;
  return InitialValues{.kind = InitKind::kRandom, .low = *low, .high = *high};
}

std::string initial_values_name(const InitialValues& init) {
  switch (init.kind) {
    case InitKind::kOptimistic:
      return "optimistic";
    case InitKind::kZero:
      return "zero";
    case InitKind::kRandom:
      return init.bounds ? "random:bounds" : fmt::format("random:{},{}", init.low, init.high);
  }
  return "?";
}

QTable initial_table(const WorldSpec& spec, const Vector& w, const InitialValues& init, Rng& rng) {
  const auto m = static_cast<Eigen::Index>(spec.objectives.size());
  switch (init.kind) {
    case InitKind::kOptimistic:
      return QTable::filled(spec, w, spec.return_max);
    case InitKind::kZero:
      return QTable::filled(spec, w, Vector::Zero(m));
    case InitKind::kRandom: {
      const Vector low = init.bounds ? spec.return_min : Vector::Constant(m, init.low);
      const Vector high = init.bounds ? spec.return_max : Vector::Constant(m, init.high);
      QTable t = QTable::filled(spec, w, (low + high) / 2);
      for (std::size_t e = 0; e < t.q.size(); ++e) {
        double* qv = &t.qv[e * static_cast<std::size_t>(m)];
        double q = 0;
        for (Eigen::Index k = 0; k < m; ++k) {
          qv[k] = low[k] + (high[k] - low[k]) * rng.uniform();
          q += w[k] * qv[k];
        }
        t.q[e] = q;
      }
      return t;
    }
  }
  return QTable::filled(spec, w, spec.return_max);
}

QTable initial_table(const WorldSpec& spec, const Vector& w) {
  return QTable::filled(spec, w, spec.return_max);
}

Episode learn_episode(World& world, int start, QTable& table, const Vector& w, const SqlConfig& c, Rng& rng) {
  const int objectives = table.objectives;
  Episode ep = episode_loop(
      world, start, table.actions, objectives, true, c.epsilon, rng,
      [&](int s) { return table.greedy(s, rng); },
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
          for (int k = 0; k < objectives; ++k)
            qv[k] += c.alpha * (r.reward[k] + c.gamma * next_qv[k] - qv[k]);
        }
        table.visited[static_cast<std::size_t>(s)] = 1;
      });
  ep.scalarized = w.dot(ep.returns);
  return ep;
}

Episode greedy_episode(World& world, int start, const QTable& table, const Vector& w, Rng& rng) {
  Episode ep = episode_loop(
      world, start, table.actions, table.objectives, false, 0.0, rng,
      [&](int s) { return table.greedy(s, rng); }, [](int, int, const StepResult&) {});
  ep.scalarized = w.dot(ep.returns);
  return ep;
}

}  // namespace rpb
