// Resource Gathering: pick-ups, the safe return home, and the 10% attack rate.
#include "rpb/worlds/rg.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world_testing.h"

namespace rpb {
namespace {

class ResourceGathering : public ::testing::TestWithParam<Backend> {};

// An arena with one fixed enemy on the top row, the gold in the bottom-left corner.
Layout arena() { return parse_map("world rg\nmap\n..E..\n.....\n.....\n.....\nG.H..\nend\n", "arena"); }

TEST_P(ResourceGathering, GatheringBothResourcesAndReturningHomePaysTwo) {
  auto world = testing::make("rg", GetParam());
  world->reset(1);
  // Around the enemies: to the gold at (0,2), back, then to the gem at (1,4), and home.
  const int route[] = {kNorth, kNorth, kWest,  kNorth, kNorth, kEast,          // gold
                       kWest,  kSouth, kSouth, kEast,  kEast,  kEast, kNorth,  // gem
                       kSouth, kSouth, kSouth, kWest,  kWest};
  Vector total = Vector::Zero(2);
  StepResult r;
  for (std::size_t i = 0; i < std::size(route); ++i) {
    r = world->step(route[i]);
    total += r.reward;
    ASSERT_EQ(r.terminated, i + 1 == std::size(route)) << i;
  }
  EXPECT_EQ(total, (Vector{{2.0, 0.0}}));
  const int home = world->layout().start;
  EXPECT_EQ(r.state, home * 32 + 2 + 1);  // at home, carrying gold and gem
}

TEST_P(ResourceGathering, ReturningHomeEmptyHandedDoesNotEndTheEpisode) {
  auto world = testing::make("rg", GetParam());
  world->reset(1);
  world->step(kSouth);  // into the wall: home again, nothing carried
  EXPECT_FALSE(world->step(kEast).terminated);
  EXPECT_FALSE(world->step(kWest).terminated);
}

TEST_P(ResourceGathering, EnemyAttacksOnOneStepInTenAndTakesTheResources) {
  auto world = testing::make("rg", GetParam(), arena());
  const Layout& l = world->layout();
  const int enemy_cell = l.cell(0, 2);
  std::int64_t steps = 0, attacks = 0;
  world->reset(2024);
  for (int episode = 0; steps < 40000; ++episode) {
    if (episode > 0) world->reset();
    world->step(kWest);
    world->step(kWest);  // picks up the gold
    world->teleport(enemy_cell);
    for (;;) {
      const StepResult r = world->step(kNorth);  // into the wall: stays in the enemy's zone
      ++steps;
      if (r.terminated) {
        ++attacks;
        EXPECT_EQ(r.reward, (Vector{{0.0, -1.0}}));
        EXPECT_EQ(r.state, l.start * 32);  // sent home, carrying nothing
        break;
      }
      ASSERT_EQ(r.state, enemy_cell * 32 + 4 + 2) << "in the zone, carrying gold";
      if (r.truncated) break;
    }
  }
  const double rate = static_cast<double>(attacks) / static_cast<double>(steps);
  const double sigma = std::sqrt(0.1 * 0.9 / static_cast<double>(steps));  // 0.0015
  EXPECT_NEAR(rate, RgRules::kAttackChance, 4 * sigma);
}

INSTANTIATE_TEST_SUITE_P(Backends, ResourceGathering, ::testing::Values(Backend::kGrid, Backend::kBullet),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
}  // namespace rpb
