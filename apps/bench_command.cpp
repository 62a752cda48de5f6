#include "bench_command.h"

#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_options.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/sql.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"
#include "scenario_options.h"

namespace rpb::app {
namespace {

struct BenchArgs {
  WorldArgs world;
  double seconds = 2.0;
  std::uint64_t seed = 0;
  bool learn = false;
};

// What a benchmark measured.
struct BenchResult {
  std::int64_t steps = 0;
  std::int64_t episodes = 0;
  double seconds = 0.0;
  double steps_per_second() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0.0; }
};

// Steps a random policy for about `seconds` of wall time on the calling thread.
BenchResult bench_environment(World& world, double seconds, std::uint64_t seed) {
  using Clock = std::chrono::steady_clock;
  const auto actions = static_cast<std::uint32_t>(world.spec().action_count);
  Rng policy(derive_seed(seed, 1));
  BenchResult result;
  world.reset(seed);
  result.episodes = 1;
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(seconds);
  for (;;) {
    for (int i = 0; i < 4096; ++i) {
      const StepResult r = world.step(static_cast<int>(policy.below(actions)));
      if (r.terminated || r.truncated) {
        world.reset();
        ++result.episodes;
      }
    }
    result.steps += 4096;
    if (Clock::now() >= deadline) break;
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

// Runs SQ-L learning episodes (default config, the first preference of the world's default
// schedule) for about `seconds` of wall time on the calling thread; counts learning steps.
BenchResult bench_learning(World& world, double seconds, std::uint64_t seed) {
  using Clock = std::chrono::steady_clock;
  const Vector w = default_schedule(world.spec().name).front();
  QTable table = initial_table(world.spec(), w);
  Rng rng(derive_seed(seed, 1));
  BenchResult result;
  int start = world.reset(seed);
  const auto begin = Clock::now();
  const auto deadline = begin + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    for (int i = 0; i < 64; ++i) {
      result.steps += learn_episode(world, start, table, w, SqlConfig{}, rng).steps;
      ++result.episodes;
      start = world.reset();
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

int execute(const BenchArgs& a) {
  const WorldOptions options = world_options(a.world);
  const auto world = make_world(options);
  const BenchResult r =
      a.learn ? bench_learning(*world, a.seconds, a.seed) : bench_environment(*world, a.seconds, a.seed);
  const nlohmann::ordered_json out = {{"world", world->spec().name},
                                      {"backend", a.world.backend},
                                      {"measure", a.learn ? "sql-learning-steps" : "environment-steps"},
                                      {"steps_per_second", r.steps_per_second()},
                                      {"steps", r.steps},
                                      {"episodes", r.episodes},
                                      {"seconds", r.seconds},
                                      {"ticks_per_action", a.world.ticks_per_action},
                                      {"physics", physics_json(options.physics, options.drift)},
                                      {"scenario", a.world.scenario_record}};
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Measure raw environment steps per second on one core");
  add_world_options(*cmd, args->world);
  add_scenario_option(*cmd, args->world);
  cmd->add_option("--seconds", args->seconds, "Wall time to measure for, seconds")
      ->check(real_in(0, kMaxBenchSeconds, false))
      ->capture_default_str();
  cmd->add_flag("--learn", args->learn, "Measure SQ-L learning steps instead of raw environment steps");
  cmd->add_option("--seed", args->seed, "Seed")->check(kCount)->capture_default_str();
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    use_scenario(*cmd, args->world, &args->seed);
    return execute(*args);
  };
}

}  // namespace rpb::app
