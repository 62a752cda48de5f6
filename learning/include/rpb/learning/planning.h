// Exact planning on the grid reference model: finite-horizon value iteration for a preference,
// with per-objective value vectors, on any valid layout of any registered world.
//
// The model planned over is the world's own rules on the grid backend's moves, through its
// planning model (rpb/worlds/planning_model.h): a state is (t, cell, s) for t = 0 .. step_limit,
// s the part of the rules' episode state that decides the future (nothing in dst, the carried
// resources in rg, the waiting victims in sar), and every random event of the rules (rg's attack,
// sar's deaths) is enumerated with its probability. An episode that reaches the step limit ends
// with no further reward (truncation).
// Backward induction from the limit gives the optimal scalarized value and, for the greedy
// policy, its value vector, from the layout's start at t = 0. Among equally good actions the
// one with the higher sum of objective values wins (then the lowest index), so that at an
// extremum weight, where one objective is ignored, no weakly dominated vector is returned.
// The work of a plan is estimated from the layout before anything is allocated, and a layout
// beyond kPlanningBudget is refused (a 64 x 64 sar map with 8 victims would take hours).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rpb/worlds/layout.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Equally good actions within this relative tolerance are tie-broken by the sum of objectives.
inline constexpr double kPlanTieTolerance = 1e-12;

/// The most outcome evaluations one plan may take (about four seconds on one core).
inline constexpr double kPlanningBudget = 2e8;

/// Why rpb does not plan over `layout` (no model for its world, or beyond kPlanningBudget by its
/// planning model's estimate, PlanningModel::work), or empty.
std::string planning_problem(const Layout& layout);

/// What planning for one preference found, from the start state.
struct Plan {
  double scalarized = 0.0;  ///< Optimal expected discounted scalarized return.
  Vector value;             ///< Expected discounted return per objective of the optimal policy.
};

/// Plans optimally for preference `w` on `layout` with discount `gamma` in [0, 1].
/// Throws std::invalid_argument for a layout rpb cannot plan over (planning_problem).
Plan plan(const Layout& layout, const Vector& w, double gamma);

/// A plan with the greedy policy that attains it: the action for every planning state (t, cell,
/// s) of the layout's planning model (rpb/worlds/planning_model.h), so that it can be played in
/// a World (World::plan_position gives the cell and s; t is the actions taken).
struct PlannedPolicy {
  Plan plan;                          ///< What `plan` returns for the same arguments.
  int horizon = 0;                    ///< The planning horizon (the world's step limit).
  int cells = 0;                      ///< The layout's cell count.
  int states = 0;                     ///< The planning model's state indices.
  std::vector<std::uint8_t> actions;  ///< Index (t * cells + cell) * states + s.
  /// The planned action after `t` actions in `cell` with planning state `state`; t at or beyond
  /// the horizon, where nothing more is planned, gives the action of the last step.
  int action(int t, int cell, int state) const;
};

/// `plan` with its greedy policy. Throws as `plan` does.
PlannedPolicy plan_policy(const Layout& layout, const Vector& w, double gamma);

}  // namespace rpb
