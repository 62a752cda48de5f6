// Resource Gathering (Barrett & Narayanan 2008): the rules shared by both backends and the
// planner (rules.h).
//
// Objectives [resources, enemy]. Entering the gold or gem cell picks the resource up. On each
// action that touches an enemy's zone the agent is attacked with probability kAttackChance (one
// draw per action): enemy -1, the carried resources are lost, the agent is sent home and the
// episode ends. Reaching home carrying at least one resource gives +1 per resource and ends the
// episode. Step limit 100. State: the paper's <X, Y, G, Gem, E> (cell; the cell is the gold's;
// the cell is the gem's; the last action touched an enemy's zone); under StateEncoding::kPaper
// state = cell * 8 + G * 4 + Gem * 2 + E, under kMarkov (the default) also the carried flags:
// state = cell * 32 + G * 16 + Gem * 8 + E * 4 + carrying_gold * 2 + carrying_gem.
#pragma once

#include <string>
#include <vector>

#include "rpb/worlds/rules.h"

namespace rpb {

/// What Resource Gathering's two rule sets (rg, rg3) read from a layout.
struct ResourceLayout {
  std::uint64_t enemies = 0;
  int gold = -1, gem = -1;  ///< Item indices, -1 when absent.
  int gold_cell = -1, gem_cell = -1;
  int home = 0;

  /// The resources, enemies and home of `layout`.
  static ResourceLayout of(const Layout& layout);
  /// The map check both rule sets share: one gold or one gem or both, at most one of each.
  static std::string problem(const Layout& layout);
};

/// Picks up what `move` touched into the carried flags `state.gold`, `state.gem` (both RG rule
/// sets); returns kEventPickUp when something new was picked up.
template <class State>
std::uint32_t pick_up(const ResourceLayout& r, State& s, const Move& move) {
  const bool gold = r.gold >= 0 && (move.touched >> r.gold & 1u) && !s.gold;
  const bool gem = r.gem >= 0 && (move.touched >> r.gem & 1u) && !s.gem;
  s.gold = s.gold || gold;
  s.gem = s.gem || gem;
  return gold || gem ? kEventPickUp : 0u;
}

/// The rules of Resource Gathering.
struct RgRules {
  static constexpr int kStepLimit = 100;
  static constexpr double kAttackChance = 0.1;

  struct Model {
    ResourceLayout resources;
    bool markov = true;  ///< The carried resources are part of the state.
  };
  struct State {
    bool gold = false, gem = false;  ///< Carried.
  };

  static Model model(const Layout& layout, StateEncoding encoding);
  static WorldSpec spec(const Model& model, const Layout& layout);
  static State begin(const Model&, Rng&) { return {}; }
  static int start_state(const Model& m, const State& s, int cell) { return encode(m, s, cell, false); }

  /// The transition of one action.
  template <class Chance>
  static Outcome step(const Model& m, State& s, const Move& move, std::int64_t, Chance& chance) {
    const ResourceLayout& r = m.resources;
    Outcome out{.reward = Vector{{0.0, 0.0}}, .events = move.blocked() ? kEventBump : 0u};
    out.events |= pick_up(r, s, move);
    const bool enemy = (move.touched & r.enemies) != 0;
    if (enemy && chance.draw(kAttackChance)) {
      out.reward[1] = -1.0;
      out.events |= kEventAttack;
      s.gold = s.gem = false;
      out.terminated = true;
      out.teleport = r.home;
      out.state = encode(m, s, r.home, false);
      return out;
    }
    if (move.cell == r.home && (s.gold || s.gem)) {
      out.reward[0] = (s.gold ? 1.0 : 0.0) + (s.gem ? 1.0 : 0.0);
      out.terminated = true;
      out.events |= kEventDelivery;
    }
    out.state = encode(m, s, move.cell, enemy);
    return out;
  }

  /// Marks carried resources as taken in the snapshot's item bodies.
  static void describe(const Model& model, const State& state, std::vector<Body>& items);

  /// Planning states: what is carried.
  static int plan_states(const Model&) { return 4; }
  static int plan_index(const Model&, const State& s) { return (s.gold ? 2 : 0) | (s.gem ? 1 : 0); }
  static State plan_state(const Model&, int index) {
    return {.gold = (index & 2) != 0, .gem = (index & 1) != 0};
  }
  static int plan_start(const Model&) { return 0; }
  static double plan_branching(const Model&) { return 2; }  // attacked or not

 private:
  static int encode(const Model& m, const State& s, int cell, bool enemy) {
    const ResourceLayout& r = m.resources;
    if (!m.markov)
      return cell * 8 + (cell == r.gold_cell ? 4 : 0) + (cell == r.gem_cell ? 2 : 0) + (enemy ? 1 : 0);
    return cell * 32 + (cell == r.gold_cell ? 16 : 0) + (cell == r.gem_cell ? 8 : 0) + (enemy ? 4 : 0) +
           (s.gold ? 2 : 0) + (s.gem ? 1 : 0);
  }
};

}  // namespace rpb
