// WorldBatch: world i of a batch steps exactly as a single world reset with seed + i and given
// the same actions (with next-step autoreset), for any thread count, on both backends; bad
// actions and a missing reset are refused before any world moves.
#include "rpb/learning/world_batch.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rpb/worlds/registry.h"
#include "rpb/worlds/rng.h"

namespace rpb {
namespace {

// Arrays for a batch's results.
struct Buffers {
  Buffers(int n, int m)
      : states(static_cast<std::size_t>(n)),
        rewards(static_cast<std::size_t>(n * m)),
        terminated(new bool[static_cast<std::size_t>(n)]),
        truncated(new bool[static_cast<std::size_t>(n)]),
        events(static_cast<std::size_t>(n)),
        n(static_cast<std::size_t>(n)) {}
  BatchOutput out() {
    return {.states = states,
            .rewards = rewards,
            .terminated = {terminated.get(), n},
            .truncated = {truncated.get(), n},
            .events = events};
  }
  std::vector<std::int64_t> states;
  std::vector<double> rewards;
  std::unique_ptr<bool[]> terminated, truncated;
  std::vector<std::uint32_t> events;
  std::size_t n;
};

// Steps a batch and single worlds with the same random actions and compares every output.
void expect_batch_equals_single_worlds(const WorldOptions& options, int count, int threads, int steps) {
  WorldBatch batch(options, count, threads);
  const int m = static_cast<int>(batch.spec().objectives.size());
  std::vector<std::unique_ptr<World>> singles;
  std::vector<bool> ended(static_cast<std::size_t>(count), false);
  Buffers b(count, m);
  const std::uint64_t seed = 40;
  batch.reset(seed, b.out());
  for (int i = 0; i < count; ++i) {
    singles.push_back(make_world(options));
    ASSERT_EQ(b.states[static_cast<std::size_t>(i)],
              singles.back()->reset(seed + static_cast<std::uint64_t>(i)));
  }
  Rng rng(3);
  std::vector<std::int64_t> actions(static_cast<std::size_t>(count));
  int episodes_ended = 0;
  for (int t = 0; t < steps; ++t) {
    for (auto& a : actions) a = rng.below(kActionCount);
    batch.step(actions, b.out());
    for (int i = 0; i < count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      World& w = *singles[k];
      if (ended[k]) {
        ASSERT_EQ(b.states[k], w.reset()) << "world " << i << " step " << t;
        for (int j = 0; j < m; ++j)
          ASSERT_EQ(b.rewards[k * static_cast<std::size_t>(m) + static_cast<std::size_t>(j)], 0.0);
        ASSERT_FALSE(b.terminated[k] || b.truncated[k]);
        ended[k] = false;
        continue;
      }
      const StepResult r = w.step(static_cast<int>(actions[k]));
      ASSERT_EQ(b.states[k], r.state) << "world " << i << " step " << t;
      for (int j = 0; j < m; ++j)
        ASSERT_EQ(b.rewards[k * static_cast<std::size_t>(m) + static_cast<std::size_t>(j)], r.reward[j]);
      ASSERT_EQ(b.terminated[k], r.terminated);
      ASSERT_EQ(b.truncated[k], r.truncated);
      ASSERT_EQ(b.events[k], r.events);
      ended[k] = r.terminated || r.truncated;
      episodes_ended += ended[k];
    }
  }
  EXPECT_GT(episodes_ended, count) << "the autoreset path was exercised";
}

TEST(WorldBatch, EachWorldStepsAsASingleWorldSeededWithSeedPlusItsIndex) {
  for (const std::string& name : world_names())
    for (const int threads : {1, 2, 3}) {
      SCOPED_TRACE(name + " threads " + std::to_string(threads));
      expect_batch_equals_single_worlds(
          {.name = name, .backend = Backend::kGrid, .relocation = {.every_episodes = 3, .fraction = 0.5}}, 37,
          threads, 600);
    }
}

TEST(WorldBatch, EachBulletWorldStepsAsASingleWorld) {
  for (const std::string& name : world_names()) {
    SCOPED_TRACE(name);
    expect_batch_equals_single_worlds({.name = name, .backend = Backend::kBullet}, 5, 2, 250);
  }
}

TEST(WorldBatch, RefusesBadActionsAndAStepBeforeResetBeforeAnyWorldMoves) {
  WorldBatch batch({.name = default_world(), .backend = Backend::kGrid}, 4, 2);
  Buffers b(4, static_cast<int>(batch.spec().objectives.size()));
  std::vector<std::int64_t> actions = {0, 1, 2, 3};
  EXPECT_THROW(batch.step(actions, b.out()), std::invalid_argument);
  batch.reset(1, b.out());
  const std::vector<std::int64_t> start = b.states;
  actions[2] = kActionCount;
  EXPECT_THROW(batch.step(actions, b.out()), std::invalid_argument);
  EXPECT_EQ(b.states, start);
  actions[2] = -1;
  EXPECT_THROW(batch.step(actions, b.out()), std::invalid_argument);
  EXPECT_THROW(batch.step(std::vector<std::int64_t>{0, 1}, b.out()), std::invalid_argument);
  EXPECT_THROW(WorldBatch({.name = default_world(), .backend = Backend::kGrid}, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rpb
