// Pursuing enemies in the force dynamics (docs/physics.md, "Pursuing enemies"): outside its zone
// an enemy keeps to its post; inside, it comes straight at a still agent at its speed and touches
// it at the hand-computed time t = (d - r) / s; it needs the force dynamics and a world that has
// pursuers; a seed replays it bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/rng.h"
#include "world_testing.h"

namespace rpb {
namespace {

// Bullet integrates in single precision: a ball driven at constant speed is where the speed puts
// it within the rounding of positions near 4 m over a few dozen steps.
constexpr double kExact = 1e-5;  // metres: straight-line motion at constant speed
constexpr double kNear = 1e-5;   // metres: following a gliding post

// rg in the force dynamics with its enemies pursuing and, with zero thrust, a still agent; the
// state is the rules' (no velocity class).
WorldOptions still_rg() {
  WorldOptions o{.name = "rg", .pursuit = true};
  o.physics.dynamics = Dynamics::kForce;
  o.physics.force.thrust = 0.0;
  o.physics.force.velocity_state = false;
  return o;
}

Point body_of_item(const World& world, int item) {
  const Snapshot snapshot = world.snapshot();
  for (const Body& b : snapshot.bodies)
    if (b.item == item) return {b.x, b.y};
  ADD_FAILURE() << "no body for item " << item;
  return {};
}

int item_at(const Layout& layout, int row, int col) {
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (layout.items[i].cell == layout.cell(row, col)) return static_cast<int>(i);
  return -1;
}

bool touched_enemy(const StepResult& r) {
  // rg's Markov state: cell * 32 + G * 16 + Gem * 8 + E * 4 + carried; an attack sends the agent
  // home with E clear, so either says that the action touched an enemy's zone.
  return (r.events & kEventAttack) != 0 || ((r.state >> 2) & 1) != 0;
}

TEST(PursuingEnemies, OutsideItsZoneAnEnemyKeepsToItsPost) {
  // The agent stays at home, (4, 2) at (2, 0) m: the enemies' posts, (1, 2) patrolling to (1, 3)
  // and (0, 3), are at least 3 m away, beyond the 2.5 m zone.
  const auto world = make_world(still_rg());
  world->reset(1);
  const Layout& layout = world->layout();
  const int patrol = item_at(layout, 1, 2), fixed = item_at(layout, 0, 3);
  ASSERT_GE(patrol, 0);
  ASSERT_GE(fixed, 0);
  for (int step = 1; step <= 12; ++step) {
    const StepResult r = world->step(kEast);
    EXPECT_FALSE(touched_enemy(r));
    const Point post = item_position_at(layout, layout.items[static_cast<std::size_t>(patrol)], step);
    EXPECT_NEAR(body_of_item(*world, patrol).x, post.x, kNear) << "step " << step;
    EXPECT_NEAR(body_of_item(*world, patrol).y, post.y, kNear) << "step " << step;
    EXPECT_EQ(body_of_item(*world, fixed).x, 3.0);
    EXPECT_EQ(body_of_item(*world, fixed).y, 4.0);
  }
}

TEST(PursuingEnemies, InsideItsZoneAnEnemyReachesAStillAgentAtTheHandComputedTime) {
  // The agent stands still at (3, 2), (2, 1) m. The enemy at (1, 2), (2, 3) m, is d = 2 m away,
  // its post (gliding to (3, 3) m) stays within 2.5 m of the agent, so it comes straight down at
  // s = 2 m/s: y = 3 - 2 t. It touches the agent when the distance across the floor falls below
  // r = sqrt(0.65^2 - 0.05^2) = 0.648 m (agent radius 0.3 plus ball radius 0.35, less the 5 cm
  // their centres differ in height; docs/physics.md, "Pursuing enemies"), at t = (d - r) / s =
  // 0.676 s: within the third action (0.5 to 0.75 s), not in the first two. The other enemy,
  // (0, 3) at (3, 4) m, is 3.2 m away and stays.
  const auto world = make_world(still_rg());
  world->reset(1);
  const Layout& layout = world->layout();
  world->teleport(layout.cell(3, 2));
  const int enemy = item_at(layout, 1, 2), other = item_at(layout, 0, 3);
  const double s = 2.0, d = 2.0, r = std::sqrt(0.65 * 0.65 - 0.05 * 0.05), tau = 0.25;
  const double contact = (d - r) / s;
  ASSERT_GT(contact, 2 * tau);
  ASSERT_LE(contact, 3 * tau);
  for (int action = 1; action <= 2; ++action) {
    const StepResult result = world->step(kWest);
    EXPECT_FALSE(touched_enemy(result)) << "action " << action;
    EXPECT_NEAR(body_of_item(*world, enemy).x, 2.0, kExact);
    EXPECT_NEAR(body_of_item(*world, enemy).y, 3.0 - s * action * tau, kExact);
    EXPECT_EQ(body_of_item(*world, other).x, 3.0);
    EXPECT_EQ(body_of_item(*world, other).y, 4.0);
  }
  EXPECT_TRUE(touched_enemy(world->step(kWest)));
}

TEST(PursuingEnemies, NeedTheForceDynamicsAndAWorldWithPursuers) {
  WorldOptions servo{.name = "rg", .pursuit = true};
  EXPECT_THROW(make_world(servo), std::invalid_argument);
  for (const WorldDefinition& d : world_registry()) {
    if (d.pursuit.zone > 0) continue;
    WorldOptions none{.name = d.name, .pursuit = true};
    none.physics.dynamics = Dynamics::kForce;
    EXPECT_THROW(make_world(none), std::invalid_argument) << d.name;
  }
  WorldOptions slow = still_rg();
  slow.pursuit = false;
  slow.physics.force.pursuit = {.zone = 2.0, .speed = 0.0};
  EXPECT_THROW(make_world(slow), std::invalid_argument);
}

TEST(PursuingEnemies, ASeedReplaysBitIdentically) {
  WorldOptions o{.name = "rg", .pursuit = true};
  o.physics.dynamics = Dynamics::kForce;
  auto play = [](World& world, std::uint64_t seed) {
    std::vector<double> trace;
    Rng policy(seed + 1);
    world.reset(seed);
    for (int episode = 0; episode < 5; ++episode) {
      if (episode > 0) world.reset();
      for (bool done = false; !done;) {
        const StepResult r = world.step(static_cast<int>(policy.below(kActionCount)));
        done = r.terminated || r.truncated;
        trace.push_back(r.state);
        trace.push_back(r.reward[1]);
        const Snapshot s = world.snapshot();
        for (const Body& b : s.bodies)
          if (b.moving || b.kind == BodyKind::kAgent) trace.insert(trace.end(), {b.x, b.y});
      }
    }
    return trace;
  };
  const auto a = make_world(o), b = make_world(o);
  const std::vector<double> first = play(*a, 4);
  EXPECT_EQ(first, play(*b, 4));
  EXPECT_EQ(first, play(*a, 4));
}

}  // namespace
}  // namespace rpb
