// The events a world reports for the HUD: what an action did, and what happened before an episode.
#include <gtest/gtest.h>

#include "world_testing.h"

namespace rpb {
namespace {

TEST(Events, DeepSeaTreasureReportsBumpsAndTreasures) {
  auto world = testing::make("dst", Backend::kGrid);
  world->reset(1);
  EXPECT_EQ(world->step(kNorth).events, kEventBump);  // out of the grid at the surface
  const StepResult r = world->step(kSouth);           // the 1-treasure just below the start
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.events, kEventTreasure);
}

TEST(Events, ResourceGatheringReportsPickUpsDeliveriesAndAttacks) {
  auto world = testing::make("rg", Backend::kGrid);
  world->reset(1);
  // Around the enemies to the gold at (0,2), and straight back home around them.
  const int route[] = {kNorth, kNorth, kWest, kNorth, kNorth, kEast};
  StepResult r;
  for (int a : route) r = world->step(a);
  EXPECT_EQ(r.events, kEventPickUp);
  for (int a : {kWest, kSouth, kSouth, kEast, kSouth, kSouth}) r = world->step(a);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.events, kEventDelivery);
  // Standing next to the fixed enemy at (0,3) and stepping into it until attacked.
  bool attacked = false;
  for (int i = 0; i < 500 && !attacked; ++i) {
    world->reset();
    world->teleport(world->layout().cell(0, 4));
    attacked = (world->step(kWest).events & kEventAttack) != 0;
  }
  EXPECT_TRUE(attacked);
}

TEST(Events, SearchAndRescueReportsFireRescuesAndDeaths) {
  auto world = testing::make("sar", Backend::kGrid);
  world->reset(3);
  const Layout& l = world->layout();
  world->teleport(l.cell(4, 1));  // east of the fire at (4,0)
  EXPECT_NE(world->step(kWest).events & kEventFire, 0u);
  world->teleport(l.cell(0, 1));  // east of the victim at (0,0)
  EXPECT_NE(world->step(kWest).events & kEventRescue, 0u);
  std::uint32_t seen = 0;
  for (int i = 0; i < 200; ++i) {  // stand still until the others die
    const StepResult r = world->step(kNorth);
    seen |= r.events;
    if (r.terminated || r.truncated) break;
  }
  EXPECT_NE(seen & kEventDeath, 0u);
}

TEST(Events, RelocationIsReportedBeforeTheEpisode) {
  auto world = make_world({.name = "sar", .backend = Backend::kGrid, .relocation = {.every_episodes = 2}});
  world->reset(5);
  EXPECT_EQ(world->episode_events(), 0u);
  world->reset();
  EXPECT_EQ(world->episode_events(), 0u);
  world->reset();  // the third episode begins after two: objects move
  EXPECT_EQ(world->episode_events(), kEventRelocation);
}

}  // namespace
}  // namespace rpb
