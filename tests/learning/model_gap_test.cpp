// The model gap's measurement against known answers: the grid model's exact plan played in the
// grid model returns the planner's value within sampling error where the world is random, in
// servo dynamics on a static layout exactly, and in force dynamics it meets hand-computed motion.
#include "rpb/learning/model_gap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rpb/learning/planning.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/world.h"

namespace rpb {
namespace {

// Deep Sea Treasure's objectives are (time, treasure); the published front's ends: the treasure
// of 1 one step south of the start, and 124 after 19 steps (tests/learning/planning_test.cpp).
const Vector kHurry{{0.95, 0.05}};
const Vector kGreedy{{0.5, 0.5}};
constexpr int kSouth = 3;
// Standard errors within which a sampled mean must meet its expectation.
constexpr double kSigmas = 4.0;

WorldOptions dst(Dynamics dynamics) {
  WorldOptions o{.name = "dst", .backend = Backend::kBullet};
  o.physics.dynamics = dynamics;
  return o;
}

TEST(ModelGap, ThePlannedPolicyTakesThePlannedFirstAction) {
  const PlannedPolicy p = plan_policy(canonical_layout("dst"), kHurry, 1.0);
  EXPECT_EQ(p.plan.value, (Vector{{-1.0, 1.0}}));
  EXPECT_EQ(p.plan.scalarized, plan(canonical_layout("dst"), kHurry, 1.0).scalarized);
  EXPECT_EQ(p.action(0, canonical_layout("dst").start, 0), kSouth);
}

TEST(ModelGap, ThePlanPlayedInServoReturnsThePublishedTreasures) {
  const auto world = make_world(dst(Dynamics::kServo));
  for (const auto& [w, expected] :
       {std::pair{kHurry, Vector{{-1.0, 1.0}}}, std::pair{kGreedy, Vector{{-19.0, 124.0}}}}) {
    const PlannedPolicy p = plan_policy(world->layout(), w, 1.0);
    ASSERT_EQ(p.plan.value, expected);
    const PlayStats s = play_policy(*world, planned_play(p), w, 1.0, 20, 7);
    EXPECT_EQ(s.mean, expected);
    EXPECT_EQ(s.scalarized, w.dot(expected));
    EXPECT_EQ(s.standard_error, 0.0);
  }
}

TEST(ModelGap, ThePlanPlayedInTheGridModelMeetsItsValueWithinSamplingErrorWhereTheWorldIsRandom) {
  // Search and Rescue's victims die at random times: the plan's value is an expectation over
  // them. (On the Bullet backend its patrolling fires glide between cells and touch the agent in
  // passing, docs/measurements.md, "Agreement of the backends": that is part of the measured gap.)
  const WorldOptions sar{.name = "sar", .backend = Backend::kGrid, .fixed_start = true};
  const auto world = make_world(sar);
  const Vector w{{0.66, 0.34}};
  const PlannedPolicy p = plan_policy(world->layout(), w, 1.0);
  const PlayStats s = play_policy(*world, planned_play(p), w, 1.0, 3000, 11);
  ASSERT_GT(s.standard_error, 0.0);
  EXPECT_LT(std::abs(s.scalarized - p.plan.scalarized), kSigmas * s.standard_error)
      << s.scalarized << " vs " << p.plan.scalarized;
}

TEST(ModelGap, WithoutNoiseOneThrustFromRestReachesTheFirstTreasure) {
  // From rest, thrust F for T = 0.25 s against friction k: x = F/(mk) (T - (1 - e^{-kT})/k) =
  // 4 (0.25 - (1 - e^{-1})/4) = e^{-1} = 0.368 m south, so the agent's centre is 0.632 m from the
  // treasure's, within the 0.65 m at which they overlap: the treasure is reached on the first
  // action, as the grid model says.
  WorldOptions o = dst(Dynamics::kForce);
  o.physics.force.direction_noise = 0;
  o.physics.force.magnitude_noise = 0;
  const auto world = make_world(o);
  const PlannedPolicy p = plan_policy(world->layout(), kHurry, 1.0);
  const PlayStats s = play_policy(*world, planned_play(p), kHurry, 1.0, 5, 3);
  EXPECT_EQ(s.mean, (Vector{{-1.0, 1.0}}));
  EXPECT_EQ(s.standard_error, 0.0);
}

TEST(ModelGap, WithoutThrustThePlanNeverLeavesTheStart) {
  // No thrust, no current: the agent stays at the start for the whole step limit, one unit of
  // time lost per action and no treasure, whatever the plan says.
  WorldOptions o = dst(Dynamics::kForce);
  o.physics.force.thrust = 0;
  const auto world = make_world(o);
  const PlannedPolicy p = plan_policy(world->layout(), kGreedy, 1.0);
  const PlayStats s = play_policy(*world, planned_play(p), kGreedy, 1.0, 3, 3);
  EXPECT_EQ(s.mean, (Vector{{-static_cast<double>(world->spec().step_limit), 0.0}}));
}

}  // namespace
}  // namespace rpb
