// Each world's per-action reward bounds (WorldSpec::reward_min, reward_max) and return bounds:
// every outcome of every action the rules allow lies inside the per-action bounds, and each bound
// is attained by some outcome (so the bounds are tight); random episodes on both backends, with
// moving hazards, relocation and random layouts, stay inside both.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rpb/worlds/planning_model.h"
#include "rpb/worlds/rng.h"
#include "world_testing.h"

namespace rpb {
namespace {

class RewardBounds : public ::testing::TestWithParam<std::string> {};

// Whether `v` lies in [low, high], entry by entry.
bool inside(const Vector& v, const Vector& low, const Vector& high) {
  return v.size() == low.size() && (v.array() >= low.array()).all() && (v.array() <= high.array()).all();
}

TEST_P(RewardBounds, HaveOneEntryPerObjectiveInOrder) {
  const auto world = testing::make(GetParam(), Backend::kGrid);
  const WorldSpec& spec = world->spec();
  const auto m = static_cast<Eigen::Index>(spec.objectives.size());
  ASSERT_EQ(spec.reward_min.size(), m);
  ASSERT_EQ(spec.reward_max.size(), m);
  EXPECT_TRUE((spec.reward_min.array() <= spec.reward_max.array()).all());
  // A single action's reward never exceeds what a whole episode may collect either way.
  EXPECT_TRUE((spec.reward_max.array() <= spec.return_max.array().max(0.0)).all());
  EXPECT_TRUE((spec.reward_min.array() >= spec.return_min.array().min(0.0)).all());
}

// Every outcome of every action from every free cell, planning state and time of the canonical
// layout, through the same rules the worlds step by (the planning model enumerates each random
// event with its probability).
TEST_P(RewardBounds, HoldForEveryOutcomeOfTheRulesAndAreAttained) {
  const auto world = testing::make(GetParam(), Backend::kGrid);
  const WorldSpec& spec = world->spec();
  const auto model = planning_model(world->layout());
  Vector low = Vector::Constant(spec.reward_min.size(), 1e300),
         high = Vector::Constant(spec.reward_min.size(), -1e300);
  std::vector<PlannedOutcome> out;
  for (int t = 0; t < model->horizon(); ++t)
    for (int cell = 0; cell < model->layout().cell_count(); ++cell) {
      if (model->layout().is_solid(cell)) continue;
      for (int s = 0; s < model->states(); ++s)
        for (int a = 0; a < kActionCount; ++a) {
          out.clear();
          model->outcomes(cell, s, a, t, out);
          for (const PlannedOutcome& o : out) {
            ASSERT_TRUE(inside(o.reward, spec.reward_min, spec.reward_max))
                << "t " << t << " cell " << cell << " state " << s << " action " << a << " reward "
                << o.reward.transpose();
            low = low.cwiseMin(o.reward);
            high = high.cwiseMax(o.reward);
          }
        }
    }
  EXPECT_EQ(low, spec.reward_min);
  EXPECT_EQ(high, spec.reward_max);
}

struct RandomCase {
  Backend backend;
  bool random_layout;
  int steps;
};

// Random actions; every step's reward and every episode's return inside the spec's bounds.
void check_random_steps(const std::string& name, const RandomCase& c) {
  WorldOptions options{.name = name,
                       .backend = c.backend,
                       .random_layout = c.random_layout,
                       .relocation = {.every_episodes = 5, .fraction = 0.5}};
  const auto world = make_world(options);
  const WorldSpec& spec = world->spec();
  Rng actions(17);
  world->reset(23);
  Vector episode = Vector::Zero(spec.reward_min.size());
  int episodes = 0;
  for (int i = 0; i < c.steps; ++i) {
    const StepResult r = world->step(static_cast<int>(actions.below(kActionCount)));
    ASSERT_TRUE(inside(r.reward, spec.reward_min, spec.reward_max))
        << "step " << i << ": " << r.reward.transpose();
    episode += r.reward;
    if (r.terminated || r.truncated) {
      ASSERT_TRUE(inside(episode, spec.return_min, spec.return_max))
          << "episode " << episodes << ": " << episode.transpose();
      episode.setZero();
      ++episodes;
      // Every tenth episode starts a new run, so that random layouts are drawn again.
      if (episodes % 10 == 0)
        world->reset(static_cast<std::uint64_t>(episodes));
      else
        world->reset();
    }
  }
  EXPECT_GT(episodes, 10);
}

TEST_P(RewardBounds, HoldForRandomStepsOnTheGridWithRelocationAndRandomLayouts) {
  check_random_steps(GetParam(), {.backend = Backend::kGrid, .random_layout = false, .steps = 40000});
  check_random_steps(GetParam(), {.backend = Backend::kGrid, .random_layout = true, .steps = 40000});
}

TEST_P(RewardBounds, HoldForRandomStepsOnBulletWithRelocationAndRandomLayouts) {
  check_random_steps(GetParam(), {.backend = Backend::kBullet, .random_layout = false, .steps = 4000});
  check_random_steps(GetParam(), {.backend = Backend::kBullet, .random_layout = true, .steps = 4000});
}

INSTANTIATE_TEST_SUITE_P(Worlds, RewardBounds, ::testing::ValuesIn(testing::all_worlds()),
                         [](const auto& info) { return testing::test_name(info.param); });

}  // namespace
}  // namespace rpb
