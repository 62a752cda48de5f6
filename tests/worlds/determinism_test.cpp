// Determinism in three layers: twin runs compared exactly, seeded resets that replay a fresh
// world bit for bit, and a pinned hash of a long trajectory per world and backend.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "rpb/worlds/checksum.h"
#include "rpb/worlds/rng.h"
#include "world_testing.h"

namespace rpb {
namespace {

struct Case {
  const char* world;
  Backend backend;
  std::uint64_t pinned_hash;  // regenerated only on purpose, in a commit that says why
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.world << "/" << backend_name(c.backend); }
};

// FNV-1a over the bytes of every transition and the agent's exact position.
using Hash = Fnv1a;

// A trajectory of a random policy over non-stationary episodes, hashed.
std::uint64_t trajectory_hash(World& world, int steps, std::uint64_t seed) {
  Hash hash;
  Rng policy(derive_seed(seed, 1));
  hash.add(static_cast<std::uint64_t>(world.reset(seed)));
  for (int i = 0; i < steps; ++i) {
    const StepResult r = world.step(static_cast<int>(policy.below(kActionCount)));
    hash.add(static_cast<std::uint64_t>(r.state));
    for (Eigen::Index k = 0; k < r.reward.size(); ++k) hash.add(r.reward[k]);
    hash.add(static_cast<std::uint64_t>(r.terminated) | static_cast<std::uint64_t>(r.truncated) << 1);
    const Snapshot snap = world.snapshot();
    hash.add(snap.bodies.back().x);
    hash.add(snap.bodies.back().y);
    if (r.terminated || r.truncated) hash.add(static_cast<std::uint64_t>(world.reset()));
  }
  return hash.value();
}

std::unique_ptr<World> nonstationary(const char* name, Backend backend) {
  return make_world(
      {.name = name, .backend = backend, .relocation = {.every_episodes = 10, .fraction = 0.25}});
}

class Determinism : public ::testing::TestWithParam<Case> {};

TEST_P(Determinism, TwinRunsAreIdentical) {
  auto a = nonstationary(GetParam().world, GetParam().backend);
  auto b = nonstationary(GetParam().world, GetParam().backend);
  EXPECT_EQ(trajectory_hash(*a, 5000, 42), trajectory_hash(*b, 5000, 42));
}

TEST_P(Determinism, SeededResetReplaysAFreshWorldBitForBit) {
  auto used = nonstationary(GetParam().world, GetParam().backend);
  auto fresh = nonstationary(GetParam().world, GetParam().backend);
  trajectory_hash(*used, 3000, 7);  // history that a seeded reset must wipe out
  EXPECT_EQ(trajectory_hash(*used, 5000, 42), trajectory_hash(*fresh, 5000, 42));
}

// Common random numbers (docs/algorithms.md, "Seeds"): layouts, starts, relocations, death times
// and drifts are drawn per episode from the seed, and a step's chance (RG's attacks) from a stream
// of its own, so two policies of one seed (two algorithms' runs) meet the same layouts throughout.
TEST_P(Determinism, TwoPoliciesOfOneSeedMeetTheSameLayouts) {
  auto layouts = [](std::uint64_t policy_seed) {
    auto world = make_world({.name = GetParam().world,
                             .backend = GetParam().backend,
                             .random_layout = true,
                             .relocation = {.every_episodes = 2, .fraction = 0.25}});
    Rng policy(policy_seed);
    std::vector<Layout> seen;
    world->reset(99);
    seen.push_back(world->layout());
    for (int episode = 1; episode < 40; ++episode) {
      for (int step = 0; step < 1000; ++step) {
        const StepResult r = world->step(static_cast<int>(policy.below(kActionCount)));
        if (r.terminated || r.truncated) break;
      }
      world->reset();
      seen.push_back(world->layout());
    }
    return seen;
  };
  const std::vector<Layout> a = layouts(1), b = layouts(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t e = 0; e < a.size(); ++e) EXPECT_TRUE(a[e] == b[e]) << "episode " << e + 1;
}

TEST_P(Determinism, LongTrajectoryMatchesItsPinnedHash) {
  auto world = nonstationary(GetParam().world, GetParam().backend);
  const std::uint64_t h = trajectory_hash(*world, 20000, 2026);
  EXPECT_EQ(h, GetParam().pinned_hash) << std::hex << "actual 0x" << h;
}

INSTANTIATE_TEST_SUITE_P(Worlds, Determinism,
                         ::testing::Values(Case{"sar", Backend::kGrid, 0xd36868a6c4742cbb},
                                           Case{"sar", Backend::kBullet, 0xf901f7e61574c32e},
                                           Case{"dst", Backend::kGrid, 0xaa7c9da806adfec4},
                                           Case{"dst", Backend::kBullet, 0x9e60f83d8043889b},
                                           Case{"dst-convex", Backend::kGrid, 0xa990f856c00356a6},
                                           Case{"dst-convex", Backend::kBullet, 0x701b38971c8f32a9},
                                           Case{"rg", Backend::kGrid, 0xd701752e92e11a11},
                                           Case{"rg", Backend::kBullet, 0x1e3b5bcb4b475d1f}),
                         [](const auto& info) {
                           std::string name = std::string(info.param.world) + "_" +
                                              std::string(backend_name(info.param.backend));
                           for (auto& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace rpb
