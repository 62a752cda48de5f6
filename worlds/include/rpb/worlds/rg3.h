// Resource Gathering with three objectives, as MO-Gymnasium defines it (`resource-gathering-v0`):
// the rules shared by both backends and the planner (rules.h).
//
// Objectives [enemy, gold, gem], MO-Gymnasium's reward order. Entering the gold or gem cell picks
// it up. On each action that touches an enemy's zone the agent is attacked with probability
// kAttackChance (one draw per action): enemy -1 and the episode ends. Entering home — or bumping
// into the border while standing on it — ends the episode with +1 gold and +1 gem for what is
// carried (nothing for an empty return). An action that begins and ends on home without a bump
// (in the force dynamics, a thrust from rest that does not yet carry the agent out of the cell)
// neither enters it nor bumps: the episode goes on. On the grid and in servo every unblocked move
// leaves its cell, so there this is MO-Gymnasium's rule exactly. Step limit 100 (MO-Gymnasium registers 100).
// State (both encodings; the paper does not define this world): cell * 4 + carrying_gold * 2 +
// carrying_gem, MO-Gymnasium's observation (X, Y, gold, gem).
#pragma once

#include <vector>

#include "rpb/worlds/rg.h"

namespace rpb {

/// The rules of three-objective Resource Gathering.
struct Rg3Rules {
  static constexpr int kStepLimit = 100;
  static constexpr double kAttackChance = 0.1;

  struct Model {
    ResourceLayout resources;
  };
  struct State {
    bool gold = false, gem = false;  ///< Carried.
  };

  static Model model(const Layout& layout, StateEncoding) {
    return {.resources = ResourceLayout::of(layout)};
  }
  static WorldSpec spec(const Model& model, const Layout& layout);
  static State begin(const Model&, Rng&) { return {}; }
  static int start_state(const Model&, const State& s, int cell) { return encode(s, cell); }

  /// The transition of one action.
  template <class Chance>
  static Outcome step(const Model& m, State& s, const Move& move, std::int64_t, Chance& chance) {
    const ResourceLayout& r = m.resources;
    Outcome out{.reward = Vector{{0.0, 0.0, 0.0}}, .events = move.blocked() ? kEventBump : 0u};
    out.events |= pick_up(r, s, move);
    if ((move.touched & r.enemies) != 0 && chance.draw(kAttackChance)) {
      out.reward[0] = -1.0;
      out.terminated = true;
      out.events |= kEventAttack;
    } else if (move.cell == r.home && (move.from != r.home || move.blocked())) {
      out.reward[1] = s.gold ? 1.0 : 0.0;
      out.reward[2] = s.gem ? 1.0 : 0.0;
      out.terminated = true;
      if (s.gold || s.gem) out.events |= kEventDelivery;
    }
    out.state = encode(s, move.cell);
    return out;
  }

  /// Marks carried resources as taken in the snapshot's item bodies.
  static void describe(const Model& model, const State& state, std::vector<Body>& items);

  static int plan_states(const Model&) { return 4; }
  static int plan_index(const Model&, const State& s) { return (s.gold ? 2 : 0) | (s.gem ? 1 : 0); }
  static State plan_state(const Model&, int index) {
    return {.gold = (index & 2) != 0, .gem = (index & 1) != 0};
  }
  static int plan_start(const Model&) { return 0; }
  static double plan_branching(const Model&) { return 2; }  // attacked or not

 private:
  static int encode(const State& s, int cell) { return cell * 4 + (s.gold ? 2 : 0) + (s.gem ? 1 : 0); }
};

}  // namespace rpb
