// Deep Sea Treasure (Vamplew et al. 2011): the rules shared by both backends and the planner
// (rules.h); `dst` and `dst-convex` differ only in their maps.
//
// Objectives [time, treasure]: -1 time on every action; a treasure's value when the agent reaches
// it, which ends the episode. Moves into rock or out of the grid leave the agent in place. The
// discrete state is the agent's cell (the paper's <X, Y>, under both encodings). Step limit 100
// (MO-Gymnasium's).
#pragma once

#include <bit>
#include <vector>

#include "rpb/worlds/rules.h"

namespace rpb {

/// The rules of Deep Sea Treasure.
struct DstRules {
  static constexpr int kStepLimit = 100;

  /// What a layout fixes: the treasures and their values.
  struct Model {
    std::uint64_t treasures = 0;
    std::vector<double> values;  ///< Per item.
  };
  /// Nothing but the agent's cell (kept by the motion) changes during an episode.
  struct State {};

  static Model model(const Layout& layout, StateEncoding encoding);
  static WorldSpec spec(const Model& model, const Layout& layout);
  static State begin(const Model&, Rng&) { return {}; }
  static int start_state(const Model&, const State&, int cell) { return cell; }

  /// The transition of one action.
  template <class Chance>
  static Outcome step(const Model& m, State&, const Move& move, std::int64_t, Chance&) {
    Outcome out{
        .reward = Vector{{-1.0, 0.0}}, .state = move.cell, .events = move.blocked() ? kEventBump : 0u};
    if (const std::uint64_t hit = move.touched & m.treasures) {
      out.reward[1] = m.values[static_cast<std::size_t>(std::countr_zero(hit))];
      out.terminated = true;
      out.events |= kEventTreasure;
    }
    return out;
  }

  static void describe(const Model&, const State&, std::vector<Body>&) {}

  static int plan_states(const Model&) { return 1; }
  static int plan_index(const Model&, const State&) { return 0; }
  static State plan_state(const Model&, int) { return {}; }
  static int plan_start(const Model&) { return 0; }
  static double plan_branching(const Model&) { return 1; }
};

}  // namespace rpb
