#include "rpb/learning/world_batch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace rpb {

namespace {

// Worlds per block of a batch: about four blocks per thread, so that a slow world (a Bullet
// contact) does not leave the other threads idle, and at most 256 so that blocks stay short.
int block_size(int count, int threads) { return std::clamp(count / (4 * threads), 1, 256); }

// How far ahead of the world it steps a thread prefetches: the first kPrefetchLines cache lines
// of the world object (its vtable pointer and the members a step reads first), then, once they
// are in, what World::prefetch asks for.
constexpr int kPrefetchObject = 4;
constexpr int kPrefetchStep = 2;
constexpr int kPrefetchLines = 4;
constexpr int kCacheLine = 64;

void prefetch_lines(const void* object) {
  const auto* p = static_cast<const char*>(object);
  for (std::ptrdiff_t line = 0; line < kPrefetchLines; ++line) __builtin_prefetch(p + line * kCacheLine);
}

}  // namespace

WorldBatch::WorldBatch(const WorldOptions& options, int count, int threads) : pool_(threads) {
  if (count < 1) throw std::invalid_argument(fmt::format("a batch needs at least 1 world, got {}", count));
  worlds_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) worlds_.push_back(make_world(options));
  ended_.assign(static_cast<std::size_t>(count), 0);
  block_ = block_size(count, threads);
}

void WorldBatch::check(const BatchOutput& out) const {
  const auto n = worlds_.size();
  const auto m = static_cast<std::size_t>(spec().objectives.size());
  if (out.states.size() != n || out.rewards.size() != n * m || out.terminated.size() != n ||
      out.truncated.size() != n || out.events.size() != n)
    throw std::invalid_argument(fmt::format("batch outputs must hold {} worlds x {} objectives", n, m));
}

void WorldBatch::reset(std::optional<std::uint64_t> seed, const BatchOutput& out) {
  check(out);
  pool_.run(size(), block_, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(i);
      World& w = *worlds_[k];
      out.states[k] = w.reset(seed ? std::optional(*seed + static_cast<std::uint64_t>(i)) : std::nullopt);
      out.terminated[k] = out.truncated[k] = false;
      out.events[k] = w.episode_events();
      ended_[k] = 0;
    }
  });
  started_ = true;
}

void WorldBatch::step(std::span<const std::int64_t> actions, const BatchOutput& out) {
  check(out);
  if (!started_) throw std::invalid_argument("call reset() before step()");
  if (actions.size() != worlds_.size())
    throw std::invalid_argument(fmt::format("expected {} actions, got {}", worlds_.size(), actions.size()));
  const int action_count = spec().action_count;
  for (std::size_t k = 0; k < actions.size(); ++k)
    if (!ended_[k] && (actions[k] < 0 || actions[k] >= action_count))
      throw std::invalid_argument(fmt::format("action {} of world {} is out of range (expected 0 to {})",
                                              actions[k], k, action_count - 1));
  const auto m = static_cast<std::size_t>(spec().objectives.size());
  pool_.run(size(), block_, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (i + kPrefetchObject < end) prefetch_lines(worlds_[k + kPrefetchObject].get());
      if (i + kPrefetchStep < end) worlds_[k + kPrefetchStep]->prefetch();
      World& w = *worlds_[k];
      double* reward = &out.rewards[k * m];
      if (ended_[k]) {  // next-step autoreset
        out.states[k] = w.reset();
        std::fill(reward, reward + m, 0.0);
        out.terminated[k] = out.truncated[k] = false;
        out.events[k] = w.episode_events();
        ended_[k] = 0;
        continue;
      }
      const StepResult r = w.step(static_cast<int>(actions[k]));
      out.states[k] = r.state;
      std::copy(r.reward.data(), r.reward.data() + m, reward);
      out.terminated[k] = r.terminated;
      out.truncated[k] = r.truncated;
      out.events[k] = r.events;
      ended_[k] = r.terminated || r.truncated;
    }
  });
}

}  // namespace rpb
