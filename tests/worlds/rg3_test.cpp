// Three-objective Resource Gathering, as MO-Gymnasium defines it: rewards on returning home, the
// end of the episode on any return home, and the 10% attack that ends it with -1 enemy.
#include "rpb/worlds/rg3.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world_testing.h"

namespace rpb {
namespace {

class ResourceGathering3 : public ::testing::TestWithParam<Backend> {};

TEST_P(ResourceGathering3, BothResourcesPastTheEnemiesPayOneGoldAndOneGem) {
  auto world = testing::make("rg3", GetParam());
  world->reset(1);
  // Home (4,2) to the gem (1,4), around the enemies to the gold (0,2), and home: 18 actions.
  const int route[] = {kEast, kEast,  kNorth, kNorth, kNorth,                 // gem
                       kWest, kSouth, kWest,  kWest,  kNorth, kNorth, kEast,  // gold
                       kWest, kSouth, kSouth, kEast,  kSouth, kSouth};        // home
  Vector total = Vector::Zero(3);
  StepResult r;
  for (std::size_t i = 0; i < std::size(route); ++i) {
    r = world->step(route[i]);
    total += r.reward;
    ASSERT_EQ(r.terminated, i + 1 == std::size(route)) << i;
  }
  EXPECT_EQ(total, (Vector{{0.0, 1.0, 1.0}}));
  EXPECT_EQ(r.state, world->layout().start * 4 + 2 + 1);  // at home, carrying both
}

TEST_P(ResourceGathering3, AnyReturnHomeEndsTheEpisodeEvenEmptyHanded) {
  auto world = testing::make("rg3", GetParam());
  world->reset(1);
  world->step(kWest);
  const StepResult back = world->step(kEast);
  EXPECT_TRUE(back.terminated);
  EXPECT_EQ(back.reward, (Vector{{0.0, 0.0, 0.0}}));
  world->reset(2);
  const StepResult bump = world->step(kSouth);  // into the border, staying home
  EXPECT_TRUE(bump.terminated);
}

TEST_P(ResourceGathering3, AnAttackEndsTheEpisodeWithMinusOneEnemy) {
  // Standing in the enemy's cell at (1,2): each action there is attacked with probability 0.1.
  const int attempts = 20000;
  int attacks = 0;
  auto world = testing::make("rg3", GetParam());
  const Layout& l = world->layout();
  world->reset(7);
  for (int i = 0; i < attempts; ++i) {
    world->teleport(l.cell(2, 2));
    const StepResult r = world->step(kNorth);  // into the enemy at (1,2)
    if (r.terminated) {
      ++attacks;
      EXPECT_EQ(r.reward, (Vector{{-1.0, 0.0, 0.0}}));
    }
    if (r.terminated || r.truncated) world->reset();
  }
  const double rate = static_cast<double>(attacks) / attempts;
  const double sigma = std::sqrt(0.1 * 0.9 / attempts);
  EXPECT_NEAR(rate, Rg3Rules::kAttackChance, 4 * sigma);
}

TEST(ResourceGathering3Force, AThrustThatDoesNotYetLeaveHomeDoesNotEndTheEpisode) {
  // In the force dynamics a thrust from rest carries the agent e^{-1} = 0.37 m in its action
  // (docs/physics.md, "Force dynamics"), so the first action east ends in the home cell without a
  // bump: that is neither entering home nor bumping on it, and the episode goes on. The next
  // actions east carry it out; coming back west into home ends the episode, empty-handed.
  WorldOptions o{.name = "rg3", .backend = Backend::kBullet, .fixed_start = true};
  o.physics.dynamics = Dynamics::kForce;
  o.physics.force.direction_noise = 0;
  o.physics.force.magnitude_noise = 0;
  o.physics.force.velocity_state = false;  // the state is the rules' own: cell * 4 + what is carried
  auto world = make_world(o);
  world->reset(1);
  const int home = world->layout().start;
  const StepResult first = world->step(kEast);
  EXPECT_FALSE(first.terminated);
  EXPECT_EQ(first.state, home * 4);  // still home, carrying nothing
  StepResult r = first;
  for (int i = 0; i < 6 && r.state / 4 == home; ++i) r = world->step(kEast);
  ASSERT_NE(r.state / 4, home) << "the agent never left home";
  EXPECT_FALSE(r.terminated);
  for (int i = 0; i < 12 && !r.terminated; ++i) r = world->step(kWest);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.state / 4, home);
  EXPECT_EQ(r.reward, (Vector{{0.0, 0.0, 0.0}}));
}

INSTANTIATE_TEST_SUITE_P(Backends, ResourceGathering3, ::testing::Values(Backend::kGrid, Backend::kBullet),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
}  // namespace rpb
