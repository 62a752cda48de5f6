// The contract between a world's rules and the motion backends.
//
// A backend moves the agent for one action and reports a `Move`: where it ended and which objects
// it touched. A world's rules (dst.h, rg.h, sar.h) turn a Move into an `Outcome`: the reward
// vector, whether the episode ended, the discrete state, and whether the agent is sent elsewhere.
// Rules never know which backend produced the Move; that is how both backends share them.
#pragma once

#include <cstdint>

#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// What the agent's motion did during one action.
struct Move {
  int from = 0;                ///< Cell at the start of the action.
  int cell = 0;                ///< Cell at the end of the action.
  std::uint64_t touched = 0;   ///< Bit i set when item i was touched (see docs/worlds.md).
  bool blocked() const { return cell == from; }
};

/// What the rules make of a Move.
struct Outcome {
  Vector reward;            ///< Reward vector in the world's objective order.
  bool terminated = false;  ///< The task reached a terminal state.
  int state = 0;            ///< The discrete state after the action.
  int teleport = -1;        ///< A cell the agent is sent to at rest (-1: stays where it is).
};

/// Bit mask of the items of `layout` whose kind is `kind`.
std::uint64_t items_of_kind(const Layout& layout, ItemKind kind);

}  // namespace rpb
