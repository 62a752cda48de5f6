#include "rpb/learning/planning.h"

#include <fmt/format.h>

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/input.h"
#include "rpb/worlds/planning_model.h"

namespace rpb {

std::string planning_problem(const Layout& layout) {
  std::unique_ptr<PlanningModel> model;
  try {
    model = planning_model(layout);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (const double work = model->work(); work > kPlanningBudget)
    return fmt::format(
        "planning over this {}x{} {} layout would take about {:.3g} outcome evaluations per preference, "
        "beyond the budget of {:.3g}",
        layout.rows, layout.cols, excerpt(layout.world), work, kPlanningBudget);
  return {};
}

namespace {

// Backward induction; writes the greedy action of every planning state into `policy` when given.
Plan induct(const Layout& layout, const Vector& w, double gamma, PlannedPolicy* policy) {
  if (!(gamma >= 0 && gamma <= 1)) throw std::invalid_argument("gamma must be in [0, 1]");
  if (const std::string problem = planning_problem(layout); !problem.empty())
    throw std::invalid_argument(problem);
  const auto model = planning_model(layout);
  const int objectives = model->objectives();
  const int extras = model->states();
  const auto cells = static_cast<std::size_t>(layout.cell_count());
  const auto size = cells * static_cast<std::size_t>(extras);
  const auto m = static_cast<std::size_t>(objectives);
  // Values at time t + 1 (`next`) and t (`now`), per (cell, planning state): scalarized and per objective.
  std::vector<double> next_s(size, 0.0), now_s(size, 0.0);
  std::vector<double> next_v(size * m, 0.0), now_v(size * m, 0.0);
  std::vector<PlannedOutcome> outcomes;
  if (policy != nullptr) {
    policy->horizon = model->horizon();
    policy->cells = layout.cell_count();
    policy->states = extras;
    policy->actions.assign(static_cast<std::size_t>(model->horizon()) * size, 0);
  }
  for (int t = model->horizon() - 1; t >= 0; --t) {
    for (int cell = 0; cell < layout.cell_count(); ++cell) {
      if (layout.is_solid(cell)) continue;
      for (int x = 0; x < extras; ++x) {
        double best = -1e300;
        int best_a = 0;
        Vector best_v = Vector::Zero(objectives);
        for (int a = 0; a < kActionCount; ++a) {
          outcomes.clear();
          model->outcomes(cell, x, a, t, outcomes);
          double q = 0;
          Vector qv = Vector::Zero(objectives);
          for (const PlannedOutcome& o : outcomes) {
            const std::size_t k = static_cast<std::size_t>(o.cell) * static_cast<std::size_t>(extras) +
                                  static_cast<std::size_t>(o.state);
            q += o.p * w.dot(o.reward);
            qv += o.p * o.reward;
            if (!o.terminal) {
              q += o.p * gamma * next_s[k];
              for (std::size_t j = 0; j < m; ++j)
                qv[static_cast<Eigen::Index>(j)] += o.p * gamma * next_v[k * m + j];
            }
          }
          // Among equally good actions prefer the higher sum of objectives, so that extremum
          // weights (where an objective is ignored) give no weakly dominated value vector.
          const double tol = kPlanTieTolerance * (1.0 + std::abs(q));
          if (q > best + tol ||
              (q >= best - tol && qv.sum() > best_v.sum() + kPlanTieTolerance * (1.0 + std::abs(qv.sum()))))
            best = q, best_v = qv, best_a = a;
        }
        const std::size_t k =
            static_cast<std::size_t>(cell) * static_cast<std::size_t>(extras) + static_cast<std::size_t>(x);
        if (policy != nullptr)
          policy->actions[static_cast<std::size_t>(t) * size + k] = static_cast<std::uint8_t>(best_a);
        now_s[k] = best;
        for (std::size_t j = 0; j < m; ++j) now_v[k * m + j] = best_v[static_cast<Eigen::Index>(j)];
      }
    }
    std::swap(now_s, next_s);
    std::swap(now_v, next_v);
  }
  const std::size_t k = static_cast<std::size_t>(layout.start) * static_cast<std::size_t>(extras) +
                        static_cast<std::size_t>(model->start_state());
  Plan result{.scalarized = next_s[k], .value = Vector(objectives)};
  for (std::size_t j = 0; j < m; ++j) result.value[static_cast<Eigen::Index>(j)] = next_v[k * m + j];
  return result;
}

}  // namespace

Plan plan(const Layout& layout, const Vector& w, double gamma) { return induct(layout, w, gamma, nullptr); }

PlannedPolicy plan_policy(const Layout& layout, const Vector& w, double gamma) {
  PlannedPolicy policy;
  policy.plan = induct(layout, w, gamma, &policy);
  return policy;
}

int PlannedPolicy::action(int t, int cell, int state) const {
  assert(cell >= 0 && cell < cells && state >= 0 && state < states && t >= 0 && "outside the plan");
  const int step = t < horizon ? t : horizon - 1;
  return actions[(static_cast<std::size_t>(step) * static_cast<std::size_t>(cells) +
                  static_cast<std::size_t>(cell)) *
                     static_cast<std::size_t>(states) +
                 static_cast<std::size_t>(state)];
}

}  // namespace rpb
