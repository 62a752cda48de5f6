// Playing a fixed policy in a world and summarising its returns: the measurement behind the
// model gap (docs/measurements.md, "The model gap"), where the grid model's exact plan and a learned
// policy are played in servo and force dynamics.
//
// An episode's return is discounted per objective by the given discount, as the planner's value
// is (planning.h), so that the exact plan played in the dynamics it was planned for returns its
// planned value in expectation (exactly, where the world has no random events).
#pragma once

#include <cstdint>
#include <functional>

#include "rpb/learning/planning.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// What `episodes` played episodes of a policy returned.
struct PlayStats {
  int episodes = 0;
  Vector mean;              ///< Mean discounted return per objective.
  double scalarized = 0.0;  ///< Mean of w . (discounted return).
  /// Standard error of that mean, sample sd (n - 1) / sqrt(n); exactly 0 when every episode's
  /// w . return is the same (then `scalarized` is that value, exactly).
  double standard_error = 0;
};

/// A policy as it is played: the action from the world's current moment, given the state the
/// world last returned, the actions taken in the episode and a generator for its ties.
using PlayPolicy = std::function<int(const World& world, int state, int step, Rng& rng)>;

/// Plays `episodes` episodes of `policy` in `world`: a reset with `seed` first, the run going on
/// after it; the policy's generator is seeded with derive_seed(seed, 1).
PlayStats play_policy(World& world, const PlayPolicy& policy, const Vector& w, double gamma, int episodes,
                      std::uint64_t seed);

/// The planned policy as a PlayPolicy: its action for the world's plan position
/// (World::plan_position) after the episode's actions so far.
PlayPolicy planned_play(const PlannedPolicy& policy);

}  // namespace rpb
