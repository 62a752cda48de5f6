// Search and Rescue: the rules shared by both backends and the planner (rules.h).
//
// Objectives [fire, time]: -5 fire on each action that touches fire, -1 time on every action and
// a further -1 time (kBumpPenalty) when the move is blocked by an obstacle or the outer wall.
// Each victim draws a death time, uniform in [kDeathMin, kDeathMax] actions, at the start of each
// episode; it dies when that many actions have passed without its rescue, and is rescued when the
// agent reaches it alive. The planner sees the same deaths as events: a victim still waiting after
// action t - 1 dies at action t with probability death_hazard(t), the hazard of that uniform death
// time. The episode ends when no victim is left to rescue (step limit 200).
// State: the paper's <X, Y, F, O, H> (cell; touched fire; blocked by an obstacle; rescued a
// victim, all on the last action), under StateEncoding::kPaper state = cell * 8 + F * 4 + O * 2 + H;
// under kMarkov (the default) also the set of victims still to be rescued:
// state = ((cell * 8 + F * 4 + O * 2 + H) << V) | waiting, V the number of victims.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "rpb/worlds/rules.h"

namespace rpb {

/// The rules of Search and Rescue.
struct SarRules {
  static constexpr int kStepLimit = 200;
  static constexpr double kFirePenalty = -5.0;
  static constexpr double kBumpPenalty = -1.0;
  static constexpr int kDeathMin = 25;
  static constexpr int kDeathMax = 100;
  static constexpr int kMaxVictims = 8;

  /// What a layout fixes: the fires, the victims, the encoding.
  struct Model {
    std::uint64_t fires = 0;
    std::vector<int> victims;  ///< Item index of each victim, in map order.
    bool markov = true;        ///< The waiting victims are part of the state.
  };

  /// The episode so far.
  struct State {
    unsigned waiting = 0;                  ///< Bit v: victim v still alive and not rescued.
    unsigned rescued = 0;                  ///< Bit v: victim v rescued.
    std::array<int, kMaxVictims> death{};  ///< Per victim, its death time in actions.
  };

  /// The model of a layout under `encoding`.
  static Model model(const Layout& layout, StateEncoding encoding);
  /// The world's state count, step limit and return bounds.
  static WorldSpec spec(const Model& model, const Layout& layout);
  /// Begins an episode (draws the death times).
  static State begin(const Model& model, Rng& rng);
  /// The discrete state at the start cell.
  static int start_state(const Model& model, const State& state, int cell);
  /// The probability that a victim still waiting after action t - 1 dies at action t.
  /// Inline, so that a world's step (whose chance ignores it) does not compute it.
  static constexpr double death_hazard(std::int64_t t) {
    // A death time uniform on [kDeathMin, kDeathMax], given that it is not before t: 1 / (kDeathMax - t + 1).
    if (t < kDeathMin) return 0.0;
    if (t >= kDeathMax) return 1.0;
    return 1.0 / static_cast<double>(kDeathMax - t + 1);
  }

  /// The transition of one action; `step` counts the actions taken, this one included.
  template <class Chance>
  static Outcome step(const Model& m, State& s, const Move& move, std::int64_t step, Chance& chance) {
    Outcome out{.reward = Vector{{0.0, -1.0}}};
    const bool bumped = move.blocked();
    if (bumped) out.reward[1] += kBumpPenalty, out.events |= kEventBump;
    const bool fire = (move.touched & m.fires) != 0;
    if (fire) out.reward[0] = kFirePenalty, out.events |= kEventFire;
    bool rescued = false;
    for (std::size_t v = 0; v < m.victims.size(); ++v) {
      const unsigned bit = 1u << v;
      if (!(s.waiting & bit)) continue;
      if (move.touched & (std::uint64_t{1} << m.victims[v])) {
        s.waiting &= ~bit;
        s.rescued |= bit;
        rescued = true;
        out.events |= kEventRescue;
      } else if (chance.settled(death_hazard(step), step >= s.death[v])) {
        s.waiting &= ~bit;
        out.events |= kEventDeath;
      }
    }
    out.terminated = s.waiting == 0;
    out.state = encode(m, s, move.cell, fire, bumped, rescued);
    return out;
  }

  /// Marks victims rescued or dead in the snapshot's item bodies, and gives each waiting victim
  /// its death time as the body's deadline.
  static void describe(const Model& model, const State& state, std::vector<Body>& items);

  /// Planning states: the sets of waiting victims.
  static int plan_states(const Model& model) { return 1 << model.victims.size(); }
  static int plan_index(const Model&, const State& state) { return static_cast<int>(state.waiting); }
  static State plan_state(const Model&, int index) { return {.waiting = static_cast<unsigned>(index)}; }
  static int plan_start(const Model& model) { return plan_states(model) - 1; }
  /// Deaths give 3^V outcomes over the 2^V victim sets: 1.5^V per action on average.
  static double plan_branching(const Model& model) {
    return std::pow(1.5, static_cast<double>(model.victims.size()));
  }

 private:
  static int encode(const Model& m, const State& s, int cell, bool fire, bool bumped, bool rescued) {
    const int flags = (fire ? 4 : 0) | (bumped ? 2 : 0) | (rescued ? 1 : 0);
    if (!m.markov) return cell * 8 + flags;
    return ((cell * 8 + flags) << m.victims.size()) | static_cast<int>(s.waiting);
  }
};

}  // namespace rpb
