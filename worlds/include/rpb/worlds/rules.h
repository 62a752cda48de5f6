// The contract between a world's rules, the motion backends and the planner.
//
// A world's rules (sar.h, dst.h, rg.h, rg3.h) are a const Model, built once per layout, and a
// small copyable State of the episode. A backend moves the agent for one action and reports a
// `Move`: where it ended and which objects it touched. The transition
//   Outcome Rules::step(const Model&, State&, const Move&, std::int64_t step, Chance&)
// is a pure function of its arguments: the reward vector, whether the episode ended, the discrete
// state, and whether the agent is sent elsewhere. Its only randomness comes from the Chance
// argument: a world passes WorldChance, which draws from the world's seeded generator; the exact
// planner passes an enumerator that follows every outcome with its probability
// (planning_model.h). Rules never know which backend produced the Move or who is asking: that is
// how both backends and the planner share them.
#pragma once

#include <cstdint>

#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// What the agent's motion did during one action.
struct Move {
  int from = 0;               ///< Cell at the start of the action.
  int cell = 0;               ///< Cell at the end of the action.
  std::uint64_t touched = 0;  ///< Bit i set when item i was touched (docs/physics.md, "The Bullet backend").
  /// Force dynamics: the agent moves freely, and a move is blocked when it hit a wall, an
  /// obstacle or rolling debris (`collided`); otherwise a move is blocked when it ends in the
  /// cell it began in.
  bool free = false;
  bool collided = false;  ///< Force dynamics: the agent hit a wall, an obstacle or debris during the action.
  bool blocked() const { return free ? collided : cell == from; }
};

/// What the rules make of a Move.
struct Outcome {
  Vector reward;             ///< Reward vector in the world's objective order.
  bool terminated = false;   ///< The task reached a terminal state.
  int state = 0;             ///< The discrete state after the action.
  int teleport = -1;         ///< A cell the agent is sent to at rest (-1: stays where it is).
  std::uint32_t events = 0;  ///< What happened (Event bits, world.h).
};

/// The random outcomes of a world, drawn from its seeded generator (the planner's counterpart
/// enumerates them instead; rules take either as a template argument).
class WorldChance {
 public:
  explicit WorldChance(Rng& rng) : rng_(rng) {}
  /// An event of probability `p`: drawn now (one draw from the generator).
  bool draw(double p) { return rng_.chance(p); }
  /// An event of probability `p` given the episode so far that the world settled when the episode
  /// began (`settled`, from values drawn then, such as a victim's death time): no draw.
  bool settled(double /*p*/, bool settled) { return settled; }

 private:
  Rng& rng_;
};

/// Bit mask of the items of `layout` whose kind is `kind`.
std::uint64_t items_of_kind(const Layout& layout, ItemKind kind);

/// The grid reference model's move: `action` from `cell` when `step` actions have been taken,
/// touching the objects that are in the new cell after the action (item_cell_at(step + 1)).
/// The grid backend and the planner both move by it.
Move grid_move(const Layout& layout, int cell, int action, std::int64_t step);

}  // namespace rpb
