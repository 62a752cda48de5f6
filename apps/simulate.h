// The `simulate` and `bench` subcommands: a uniformly random policy in a world.
//
// The policy's actions come from their own generator, seeded as derive_seed(seed, 1), so that the
// world's stream (seeded with `seed` itself) is the same whatever the policy draws.
#pragma once

#include <cstdint>
#include <string>

#include "rpb/worlds/world.h"

namespace rpb::app {

/// Runs `episodes` episodes of a random policy and returns the CSV text, one row per episode:
/// episode,steps,terminated,truncated,<one column per objective>.
std::string simulate_csv(World& world, std::int64_t episodes, std::uint64_t seed);

/// What a benchmark measured.
struct BenchResult {
  std::int64_t steps = 0;
  std::int64_t episodes = 0;
  double seconds = 0.0;
  double steps_per_second() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0.0; }
};

/// Steps a random policy for about `seconds` of wall time on the calling thread.
BenchResult bench(World& world, double seconds, std::uint64_t seed);

/// Runs SQ-L learning episodes (default config, the paper's first preference) for about
/// `seconds` of wall time on the calling thread; counts learning steps.
BenchResult bench_learning(World& world, double seconds, std::uint64_t seed);

}  // namespace rpb::app
