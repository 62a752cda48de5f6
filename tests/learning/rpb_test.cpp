// Robust Policy Bootstrapping: the store-or-replace rule of Algorithm 2 on scripted sequences,
// and bootstrapping that lowers the loss when a preference region comes back.
#include <gtest/gtest.h>

#include "rpb/learning/learner.h"
#include "rpb/learning/protocol.h"

namespace rpb {
namespace {

SteppingStone stone(double w1, double beta, double marker = 0) {
  SteppingStone s{.w = Vector{{w1, 1 - w1}}, .beta = beta};
  s.table.init_scalar = marker;
  return s;
}

TEST(StoreOrReplace, StoresWhenNoPolicyCoversTheRegion) {
  CoverageSet set;
  EXPECT_EQ(store_or_replace(set, stone(0.2, 1.0), Distance::kEuclidean, 0.15), 0);
  EXPECT_EQ(store_or_replace(set, stone(0.8, 1.0), Distance::kEuclidean, 0.15), 1);
  ASSERT_EQ(set.policies.size(), 2u);
}

TEST(StoreOrReplace, ReplacesOnlyAMoreRobustPolicyOfTheSameRegion) {
  CoverageSet set;
  store_or_replace(set, stone(0.20, 1.0, 1), Distance::kEuclidean, 0.15);
  // 0.25 is 0.0707 from 0.20: same region. Less robust: kept out.
  EXPECT_EQ(store_or_replace(set, stone(0.25, 0.5, 2), Distance::kEuclidean, 0.15), -1);
  EXPECT_EQ(set.policies[0].table.init_scalar, 1);
  // More robust: replaces, preference and all.
  EXPECT_EQ(store_or_replace(set, stone(0.25, 2.0, 3), Distance::kEuclidean, 0.15), 0);
  ASSERT_EQ(set.policies.size(), 1u);
  EXPECT_EQ(set.policies[0].table.init_scalar, 3);
  EXPECT_EQ(set.policies[0].w[0], 0.25);
}

TEST(StoreOrReplace, ComparesWithTheNearestPolicyWithinPhi) {
  CoverageSet set;
  set.policies = {stone(0.30, 5.0, 1), stone(0.42, 1.0, 2)};
  // 0.40 is within phi of both (0.141 and 0.028); the nearest, 0.42, is the one compared.
  EXPECT_EQ(store_or_replace(set, stone(0.40, 2.0, 3), Distance::kEuclidean, 0.15), 1);
  EXPECT_EQ(set.policies[0].table.init_scalar, 1);
  EXPECT_EQ(set.policies[1].table.init_scalar, 3);
}

// Drives a learner through a scripted schedule with one episode per preference and returns the
// coverage set it ends with.
CoverageSet script(const std::vector<double>& time_weights, double phi) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  auto learner = make_learner(Algorithm::kRpb, world->spec(), LearnerConfig{.rpb = {.phi = phi}});
  Rng rng(1);
  int start = world->reset(1);
  std::vector<double> recent;
  for (double wt : time_weights) {
    learner->begin_preference(Vector{{wt, 1 - wt}}, recent);
    recent = {learner->episode(*world, start, rng).scalarized};
    start = world->reset();
  }
  return learner->finish(recent);
}

TEST(RpbLearner, SmallPreferenceChangesKeepOneRegion) {
  const CoverageSet set = script({0.50, 0.55, 0.52, 0.58}, 0.15);
  ASSERT_EQ(set.policies.size(), 1u);  // stored once, at the end of the run
  EXPECT_EQ(set.policies[0].w[0], 0.58);
}

TEST(RpbLearner, SignificantChangesStoreOnePolicyPerRegion) {
  const CoverageSet set = script({0.2, 0.8, 0.2, 0.8, 0.5}, 0.15);
  ASSERT_EQ(set.policies.size(), 3u);
  EXPECT_EQ(set.algorithm, "rpb");
  std::vector<double> regions;
  for (const auto& p : set.policies) regions.push_back(p.w[0]);
  EXPECT_EQ(regions, (std::vector<double>{0.2, 0.8, 0.5}));
}

TEST(RpbLearner, ReturningToARegionBootstrapsFromItsStoredPolicy) {
  // A -> B -> A: on the second A the learner continues from A's stored table.
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  auto learner = make_learner(Algorithm::kRpb, world->spec(), LearnerConfig{.rpb = {.phi = 0.15}});
  Rng rng(1);
  const Vector a{{0.2, 0.8}}, b{{0.9, 0.1}};
  int start = world->reset(1);
  auto train = [&](int episodes) {
    std::vector<double> recent;
    for (int e = 0; e < episodes; ++e) {
      recent.push_back(learner->episode(*world, start, rng).scalarized);
      start = world->reset();
    }
    return recent;
  };
  learner->begin_preference(a, {});
  auto recent = train(300);
  learner->begin_preference(b, recent);
  recent = train(300);
  learner->begin_preference(a, recent);
  const CoverageSet set = learner->finish(train(1));
  ASSERT_EQ(set.policies.size(), 2u);
  // A's stored policy, learned before B, reaches 124 in 19 steps.
  const Episode greedy = greedy_episode(*world, world->reset(), set.policies[0].table, a, rng);
  EXPECT_EQ(greedy.returns[1], 124.0);
  EXPECT_EQ(greedy.steps, 19);
}

TEST(RpbLearner, BootstrappingLowersTheLossOnReturningPreferencesComparedWithReinitialising) {
  // Alternating between two regions: RPB returns to a stored policy, SQ-L starts over.
  RunConfig config{.world = {.name = "dst", .backend = Backend::kGrid},
                   .preferences = {Vector{{0.2, 0.8}}, Vector{{0.95, 0.05}}, Vector{{0.2, 0.8}},
                                   Vector{{0.95, 0.05}}, Vector{{0.2, 0.8}}, Vector{{0.95, 0.05}}},
                   .episodes_per_preference = 300,
                   .window = 50};
  config.rpb.phi = 0.15;
  auto later_loss = [&](Algorithm algorithm) {
    config.algorithm = algorithm;
    double sum = 0;
    int n = 0;
    for (const RunResult& r : run_set(config, 5, 2024, 2))
      for (std::size_t k = 2; k < r.loss.size(); ++k)
        sum += r.loss[k], ++n;  // changes back to a known region
    return sum / n;
  };
  const double rpb = later_loss(Algorithm::kRpb);
  const double sql = later_loss(Algorithm::kSql);
  std::printf("[ measured ] loss on returning preferences: rpb %.3f, sql %.3f\n", rpb, sql);
  EXPECT_LT(rpb, sql - 10.0);
}

}  // namespace
}  // namespace rpb
