// The generator's exact outputs for fixed seeds: SplitMix64, derive_seed, xoshiro256** and every
// sampler. Each world, layout and learner draws from these, so any change to them changes every
// pinned result; this test says which piece moved.
//
// The expected values come from an independent reference, this Python 3 script (written from
// Vigna's published xoshiro256** and SplitMix64, Lemire's multiply-and-reject, and the seeding
// rule of rng.h), not from the C++ code. Rng(0)'s first output, 0x99ec5f36cb75f2b4, is also the
// first output of other xoshiro256** implementations seeded by SplitMix64 from 0.
//
//   M = (1 << 64) - 1
//   def splitmix64(state):  # (new state, output)
//       state = (state + 0x9E3779B97F4A7C15) & M
//       z = ((state ^ (state >> 30)) * 0xBF58476D1CE4E5B9) & M
//       z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
//       return state, z ^ (z >> 31)
//   def derive_seed(base, index):
//       state, _ = splitmix64(base ^ ((0xD1B54A32D192ED03 * ((index + 1) & M)) & M))
//       return splitmix64(state)[1]
//   def rotl(x, k): return ((x << k) | (x >> (64 - k))) & M
//   class Rng:
//       def __init__(self, seed):
//           self.s = []
//           for _ in range(4): seed, out = splitmix64(seed); self.s.append(out)
//       def next(self):
//           s = self.s
//           result, t = (rotl((s[1] * 5) & M, 7) * 9) & M, (s[1] << 17) & M
//           s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
//           return result
//       def uniform(self): return (self.next() >> 11) / 2.0**53
//       def below(self, n):
//           while True:
//               m = (self.next() >> 32) * n
//               if (m & 0xFFFFFFFF) >= (2**32 - n) % n: return m >> 32
//       def between(self, lo, hi): return lo + self.below(hi - lo + 1)
//       def chance(self, p): return self.uniform() < p
//
// Each test's comment names the Python expression that produced its numbers (doubles printed with
// float.hex, so that they compare exactly).
#include "rpb/worlds/rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace rpb {
namespace {

constexpr std::uint64_t kMax = ~std::uint64_t{0};

TEST(SplitMix64, GivesTheReferenceOutputsFromZero) {
  // s = 0; three times: s, out = splitmix64(s)
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454fULL);
  EXPECT_EQ(state, 0xdaa66d2c7ddf743fULL);  // three golden-ratio increments, modulo 2^64
}

TEST(SplitMix64, WrapsItsStateAroundTwoToTheSixtyFour) {
  // splitmix64(M)
  std::uint64_t state = kMax;
  EXPECT_EQ(splitmix64(state), 0xe4d971771b652c20ULL);
  EXPECT_EQ(state, 0x9e3779b97f4a7c14ULL);
}

TEST(DeriveSeed, GivesTheReferenceSeeds) {
  // derive_seed(base, index)
  EXPECT_EQ(derive_seed(0, 0), 0x75856f745165f252ULL);
  EXPECT_EQ(derive_seed(0, 1), 0x5a1e518fcfcf0d64ULL);
  EXPECT_EQ(derive_seed(42, 7), 0x23cebc1cb7a32e08ULL);
  EXPECT_EQ(derive_seed(kMax, kMax), 0xe99ff867dbf682c9ULL);
}

TEST(Rng, NextGivesTheReferenceXoshiro256StarStarStream) {
  // r = Rng(0); [r.next() for _ in range(4)], and the same from Rng(12345)
  Rng zero(0);
  EXPECT_EQ(zero.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(zero.next(), 0x6aa594f1262d2d2cULL);
  Rng other(12345);
  EXPECT_EQ(other.next(), 0xbe6a36374160d49bULL);
  EXPECT_EQ(other.next(), 0x214aaa0637a688c6ULL);
  EXPECT_EQ(other.next(), 0xf69d16de9954d388ULL);
}

TEST(Rng, SeedRestartsTheStream) {
  Rng rng(12345);
  rng.next();
  rng.seed(0);
  EXPECT_EQ(rng, Rng(0));
  EXPECT_EQ(rng.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, UniformGivesTheReferenceDoubles) {
  // r = Rng(7); [r.uniform().hex() for _ in range(3)]
  Rng rng(7);
  EXPECT_EQ(rng.uniform(), 0x1.66b1f5ee9df2ep-1);
  EXPECT_EQ(rng.uniform(), 0x1.1d70f6593d20ap-2);
  EXPECT_EQ(rng.uniform(), 0x1.ade3a6932a58fp-1);
}

TEST(Rng, BelowGivesTheReferenceIntegers) {
  // r = Rng(7); [r.below(10) for _ in range(10)]
  constexpr std::array<std::uint32_t, 10> kExpected = {7, 2, 8, 9, 9, 8, 0, 1, 4, 1};
  Rng rng(7);
  for (std::size_t i = 0; i < kExpected.size(); ++i) EXPECT_EQ(rng.below(10), kExpected[i]) << "draw " << i;
}

TEST(Rng, BelowRejectsABiasedDrawAndTakesTheNext) {
  // n = 2**31 + 1 rejects about half of all draws. Rng(1)'s first raw output, 0xb3f2af6d0fc710c5,
  // falls in the rejected zone; below(n) then takes the second, 0x853b559647364cea, and the stream
  // goes on at the third, 0x92f89756082a4514. r = Rng(1); r.below(n), hex(r.next())
  constexpr std::uint32_t kN = (1u << 31) + 1;
  Rng rng(1);
  EXPECT_EQ(rng.below(kN), 1117629131u);
  EXPECT_EQ(rng.next(), 0x92f89756082a4514ULL);
  // Rng(0)'s first draw is accepted: one raw output consumed.
  Rng accepted(0);
  EXPECT_EQ(accepted.below(kN), 1291202459u);
  EXPECT_EQ(accepted.next(), 0xbf6e1f784956452aULL);
}

TEST(Rng, BelowOneIsZeroAndConsumesOneDraw) {
  Rng rng(0);
  EXPECT_EQ(rng.below(1), 0u);
  EXPECT_EQ(rng.next(), 0xbf6e1f784956452aULL);
}

TEST(Rng, BetweenGivesTheReferenceIntegersInclusive) {
  // r = Rng(7); [r.between(-3, 3) for _ in range(10)]
  constexpr std::array<int, 10> kExpected = {1, -2, 2, 3, 3, 3, -3, -3, -1, -2};
  Rng rng(7);
  for (std::size_t i = 0; i < kExpected.size(); ++i)
    EXPECT_EQ(rng.between(-3, 3), kExpected[i]) << "draw " << i;
  Rng single(7);
  EXPECT_EQ(single.between(5, 5), 5);
}

TEST(Rng, ChanceGivesTheReferenceCoinFlips) {
  // r = Rng(7); [int(r.chance(0.3)) for _ in range(10)]
  constexpr std::array<bool, 10> kExpected = {false, true, false, false, false,
                                              false, true, true,  false, true};
  Rng rng(7);
  for (std::size_t i = 0; i < kExpected.size(); ++i) EXPECT_EQ(rng.chance(0.3), kExpected[i]) << "draw " << i;
  Rng edges(7);
  EXPECT_FALSE(edges.chance(0.0));
  EXPECT_TRUE(edges.chance(1.0));
}

}  // namespace
}  // namespace rpb
