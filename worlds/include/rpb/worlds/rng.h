// The project's random number generator and its seeding rule.
//
// `Rng` is xoshiro256** seeded through SplitMix64: fast, small, and with samplers written here
// (not std:: distributions, whose output differs between standard libraries), so that a seed
// gives the same numbers on every platform. `derive_seed` is the one rule by which the seed of
// run i of an experiment is made from the experiment's base seed.
#pragma once

#include <cstdint>

namespace rpb {

/// One step of SplitMix64: advances `state` and returns a well-mixed 64-bit value.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The seed of stream `index` (a run, a worker, an episode) under `base`: independent of how many
/// streams there are or in which order they are made.
constexpr std::uint64_t derive_seed(std::uint64_t base, std::uint64_t index) {
  std::uint64_t state = base ^ (0xD1B54A32D192ED03ULL * (index + 1));
  splitmix64(state);
  return splitmix64(state);
}

/// xoshiro256** generator with portable samplers.
class Rng {
 public:
  /// Seeds the four words of state from `seed` by SplitMix64.
  explicit constexpr Rng(std::uint64_t seed = 0) { this->seed(seed); }

  /// Restarts the stream from `seed`.
  constexpr void seed(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& word : s_) word = splitmix64(sm);
  }

  /// The next raw 64-bit output.
  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// A double uniform in [0, 1), from the top 53 bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// An integer uniform in [0, n), n > 0, without bias (Lemire's multiply-and-reject).
  constexpr std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = (next() >> 32) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = (0u - n) % n;
      while (low < threshold) {
        m = (next() >> 32) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  /// An integer uniform in [lo, hi], lo <= hi.
  constexpr int between(int lo, int hi) {
    return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1)));
  }

  /// True with probability p.
  constexpr bool chance(double p) { return uniform() < p; }

  bool operator==(const Rng&) const = default;

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {};
};

}  // namespace rpb
