// RFPB's fuzzy regions and its store-and-blend rule.
#include "rpb/learning/rfpb.h"

#include <gtest/gtest.h>

#include "rpb/learning/protocol.h"

namespace rpb {
namespace {

TEST(FuzzyRegions, FiveTriangularRegionsPartitionTheWeight) {
  const auto centres = fuzzy_centres(2, 5);
  ASSERT_EQ(centres.size(), 5u);
  std::vector<double> first;
  for (const Vector& c : centres) first.push_back(c[0]);
  EXPECT_EQ(first, (std::vector<double>{1.0, 0.75, 0.5, 0.25, 0.0}));
  // w0 = 0.375: half way between the centres 0.5 and 0.25.
  const auto mu = fuzzy_memberships(Vector{{0.375, 0.625}}, centres, 5);
  EXPECT_EQ(mu, (std::vector<double>{0.0, 0.0, 0.5, 0.5, 0.0}));
  // w0 = 0.3: 0.8 in the region of 0.25, 0.2 in that of 0.5.
  const auto mu2 = fuzzy_memberships(Vector{{0.3, 0.7}}, centres, 5);
  EXPECT_NEAR(mu2[3], 0.8, 1e-12);
  EXPECT_NEAR(mu2[2], 0.2, 1e-12);
  EXPECT_EQ(fuzzy_centres(3, 3).size(), 6u);  // the lattice {0, 1/2, 1} on the 3-simplex
}

TEST(Rfpb, EveryChangeStoresInTheDominantRegionWithoutAThreshold) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  auto learner = make_learner(Algorithm::kRfpb, world->spec(), LearnerConfig{});
  Rng rng(1);
  int start = world->reset(1);
  std::vector<double> recent;
  for (double w : {0.1, 0.9, 0.52, 0.12}) {  // regions of 0, 1, 0.5, 0 (again)
    learner->begin_preference(Vector{{w, 1 - w}}, recent);
    recent.clear();
    for (int e = 0; e < 20; ++e) {
      recent.push_back(learner->episode(*world, start, rng).scalarized);
      start = world->reset();
    }
  }
  const CoverageSet set = learner->finish(recent);
  std::vector<double> stored;
  for (const auto& p : set.policies) stored.push_back(p.w[0]);
  std::sort(stored.begin(), stored.end());
  ASSERT_EQ(stored.size(), 3u);  // 0.1 and 0.12 share a region: the more robust one stays
  EXPECT_EQ(stored[1], 0.52);
  EXPECT_EQ(stored[2], 0.9);
  EXPECT_TRUE(stored[0] == 0.1 || stored[0] == 0.12);
}

TEST(Rfpb, RunsThroughTheProtocol) {
  RunConfig config{.world = {.name = "rg", .backend = Backend::kGrid},
                   .algorithm = Algorithm::kRfpb,
                   .preferences = {Vector{{0.66, 0.34}}, Vector{{0.33, 0.67}}, Vector{{0.66, 0.34}}},
                   .episodes_per_preference = 100,
                   .window = 20};
  const RunResult r = run_once(config, 4);
  EXPECT_EQ(r.coverage.algorithm, "rfpb");
  EXPECT_EQ(r.coverage.policies.size(), 2u);
  ASSERT_TRUE(r.quality.has_value());
  EXPECT_EQ(r.quality->true_cardinality, 1);
}

}  // namespace
}  // namespace rpb
